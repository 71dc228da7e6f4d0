#pragma once
// Figures of merit of docs/control.md over time windows of the tracking error e_k = y_k - y_r,k:
// MPA = mean |e|, APA = |mean e|, RMS, max |e|. A window the run did not cover wholly has no
// figures: every output shows it as not computed (null, an empty field, "-", a blank cell).
// The one place the windows of nhms-run, nhms-sweep and nhms-report are chosen and checked.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace nhms {

// [begin, end) in s.
struct TimeSpan {
  double begin_s = 0, end_s = 0;
};

// "A-B", the numbers with up to 6 significant digits: "0-12", "36.5-40.5".
std::string SpanLabel(const TimeSpan& span);

struct TimeWindow {
  std::string label;              // "0-9"
  double begin_s = 0, end_s = 0;  // [begin, end)
  TimeSpan span() const { return {begin_s, end_s}; }
};

struct WindowMetrics {
  // Only when the run covered the window wholly; else the figures are NaN.
  bool computed = false;
  double mpa = 0, apa = 0, rms = 0, max = 0;  // m
  long samples = 0;
  // The part of the window the run covered; none: the run did not reach it.
  std::optional<TimeSpan> covered;
};

// APA is a bias, |mean e|. Below a tenth of the RMS error it is the residue of an error that swings
// both ways, and its size and any ratio of two of them say nothing (issue 25: bs2/casc-lugre APA
// 511 on the paper scenario, 2-12 on another trajectory); tables show it as ~0 there
// (docs/control.md "Figures of merit").
constexpr double kApaMeaningfulShareOfRms = 0.1;
inline bool ApaIsMeaningful(const WindowMetrics& m) {
  return m.computed && m.apa >= kApaMeaningfulShareOfRms * m.rms;
}

// Each window with its figures, in the order the windows were given.
using WindowResults = std::vector<std::pair<TimeWindow, WindowMetrics>>;

// The two windows of the seed's Table 2.
std::vector<TimeWindow> PaperWindows();

// One window over the whole span, labelled by SpanLabel.
TimeWindow WholeSpanWindow(const TimeSpan& span);

// "0-9,9-11": windows [A, B) in seconds, each labelled as written, 0 <= A < B, labels distinct.
// Anything else is an InputError naming `flag` (e.g. "--windows").
std::vector<TimeWindow> ParseTimeWindows(const std::string& text, const std::string& flag);

// Whether `span` holds all of `window` (to the microsecond, the resolution of utime).
bool Covers(const TimeSpan& span, const TimeWindow& window);

// The windows a run over `run` takes by default: those of `own` (a scenario's own, e.g. the
// paper's) that it covers wholly; if none, one window over the whole run.
std::vector<TimeWindow> DefaultWindows(const std::vector<TimeWindow>& own, const TimeSpan& run);

// Windows asked for (--windows) of a run whose span is known before it starts: InputError
// naming `flag` and the run's span for a window that reaches beyond it.
void RequireWithinRun(const std::vector<TimeWindow>& windows, const TimeSpan& run,
                      const std::string& flag);

// The windows of a run over [0, duration_s] (nhms-run, and the library's runs): `requested`
// (--windows text) parsed and required within the run, else DefaultWindows of the scenario's
// `own`. InputError naming `flag`.
std::vector<TimeWindow> WindowsOfRun(const std::vector<TimeWindow>& own,
                                     const std::optional<std::string>& requested, double duration_s,
                                     const std::string& flag);

// Accumulates samples; cheap enough to run online.
class FiguresOfMerit {
 public:
  explicit FiguresOfMerit(std::vector<TimeWindow> windows);
  void Add(double t, double error);
  // `run`: the span the samples covered (none: the run has no span, e.g. it faulted).
  WindowResults Result(const std::optional<TimeSpan>& run) const;

 private:
  struct Sums {
    double abs = 0, sum = 0, sq = 0, max = 0;
    long n = 0;
  };
  std::vector<TimeWindow> windows_;
  std::vector<Sums> sums_;
};

// The windows without figures: what a run that stopped before its end reports.
WindowResults NotComputed(const std::vector<TimeWindow>& windows);

}  // namespace nhms

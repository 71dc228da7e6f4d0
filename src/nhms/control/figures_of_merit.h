#pragma once
// Figures of merit of docs/control.md over time windows of the tracking error e_k = y_k - y_r,k:
// MPA = mean |e|, APA = |mean e|, RMS, max |e|.

#include <string>
#include <vector>

namespace nhms {

struct WindowMetrics {
  double mpa = 0, apa = 0, rms = 0, max = 0;  // m
  long samples = 0;
};

struct TimeWindow {
  std::string label;  // "0-9"
  double begin_s = 0, end_s = 0;  // [begin, end)
};

// The two windows of the seed's Table 2.
std::vector<TimeWindow> PaperWindows();

// One window over a whole run of duration_s, labelled "0-D".
std::vector<TimeWindow> WholeRunWindow(double duration_s);

// "0-9,9-11": windows [A, B) in seconds, each labelled as written, 0 <= A < B, labels distinct.
// Anything else is an InputError naming `flag` (e.g. "--windows").
std::vector<TimeWindow> ParseTimeWindows(const std::string& text, const std::string& flag);

// Accumulates samples; cheap enough to run online.
class FiguresOfMerit {
 public:
  explicit FiguresOfMerit(std::vector<TimeWindow> windows);
  void Add(double t, double error);
  std::vector<std::pair<TimeWindow, WindowMetrics>> Result() const;

 private:
  struct Sums { double abs = 0, sum = 0, sq = 0, max = 0; long n = 0; };
  std::vector<TimeWindow> windows_;
  std::vector<Sums> sums_;
};

}  // namespace nhms

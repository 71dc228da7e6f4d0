// nhms-spy: a terminal monitor in the manner of lcm-spy, for machines without a display
// (docs/interfaces.md). Lists every channel heard with its type, count, undecodable messages, rate,
// period and jitter, and the latest decoded fields of the selected channel.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <sys/time.h>
#include <termios.h>
#include <unistd.h>

#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/core/stop_signal.h"
#include "nhms/monitor/channel_statistics.h"
#include "nhms/monitor/spy_table.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/lcm_url.h"
#include "nhms/transport/raw_subscription.h"

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::chrono::milliseconds kRefreshPeriod(250);  // ~4 Hz, as lcm-spy
// udpm's start-up check that multicast loops back: every LCM instance on the group sends one.
constexpr char kLcmSelfTest[] = "LCM_SELF_TEST";

struct Options {
  std::string url = nhms::DefaultLcmUrl();
  std::string prefix;  // "": every channel
  std::string channel;
  double duration_s = 0;
  double window_s = 1;
};

std::int64_t WallUtime() {
  timeval now{};
  gettimeofday(&now, nullptr);  // the clock LCM stamps received messages with
  return static_cast<std::int64_t>(now.tv_sec) * 1000000 + now.tv_usec;
}

// The terminal while the live view runs: keys without Enter, no echo, the alternate screen,
// cursor hidden; all restored on the way out.
class LiveTerminal {
 public:
  LiveTerminal() {
    keys_ = isatty(STDIN_FILENO) == 1 && tcgetattr(STDIN_FILENO, &saved_) == 0;
    if (keys_) {
      termios raw = saved_;
      raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
      raw.c_cc[VMIN] = 0;
      raw.c_cc[VTIME] = 0;
      tcsetattr(STDIN_FILENO, TCSANOW, &raw);
    }
    std::fputs("\033[?1049h\033[?25l", stdout);
  }
  ~LiveTerminal() {
    std::fputs("\033[?25h\033[?1049l", stdout);
    std::fflush(stdout);
    if (keys_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  }
  LiveTerminal(const LiveTerminal&) = delete;
  LiveTerminal& operator=(const LiveTerminal&) = delete;

  bool keys() const { return keys_; }

  // The keys pressed since the last call; arrow keys come as 'A' (up) and 'B' (down).
  std::string ReadKeys() const {
    std::string keys;
    if (!keys_) return keys;
    char buffer[64];
    const ssize_t n = read(STDIN_FILENO, buffer, sizeof(buffer));
    for (ssize_t i = 0; i < n; ++i) {
      if (buffer[i] == '\033' && i + 2 < n && buffer[i + 1] == '[') {
        keys += buffer[i + 2];
        i += 2;
      } else {
        keys += buffer[i];
      }
    }
    return keys;
  }

  void Show(const std::string& text) const {
    // Home, then each line cleared to its end, then the rest of the screen: no flicker.
    std::string frame = "\033[H";
    std::size_t begin = 0;
    while (begin < text.size()) {
      const std::size_t end = text.find('\n', begin);
      frame += text.substr(begin, end - begin) + "\033[K\n";
      if (end == std::string::npos) break;
      begin = end + 1;
    }
    frame += "\033[J";
    std::fputs(frame.c_str(), stdout);
    std::fflush(stdout);
  }

 private:
  bool keys_ = false;
  termios saved_{};
};

// The channel `step` places after `current` in `channels` (by name), wrapping around.
std::string CycleChannel(const std::vector<nhms::ChannelSnapshot>& channels,
                         const std::string& current, int step) {
  if (channels.empty()) return current;
  const auto n = static_cast<long>(channels.size());
  long index = -1;
  for (long i = 0; i < n; ++i) {
    if (channels[static_cast<std::size_t>(i)].channel == current) index = i;
  }
  if (index < 0) return channels[step > 0 ? 0 : static_cast<std::size_t>(n - 1)].channel;
  return channels[static_cast<std::size_t>(((index + step) % n + n) % n)].channel;
}

int Run(const Options& options) {
  const std::string regex =
      options.prefix.empty() ? ".*" : nhms::ChannelNames(options.prefix).prefix + ".*";
  nhms::ChannelStatistics statistics(
      options.window_s,
      nhms::ChannelNames(options.prefix.empty() ? nhms::kDefaultChannelPrefix : options.prefix));
  nhms::LcmTransport transport(options.url);
  nhms::RawSubscription all(transport, regex, [&](const nhms::RawMessage& m) {
    if (m.channel != kLcmSelfTest) statistics.Add(m.channel, m.data, m.size, m.receive_utime);
  });

  nhms::SpyView view;
  view.url = transport.url().text;
  view.subscribed = regex;
  view.window_s = options.window_s;
  view.selected = options.channel;

  const Clock::time_point start = Clock::now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };

  if (options.duration_s > 0) {  // one snapshot, for scripts and tests
    const Clock::time_point end = start + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(options.duration_s));
    while (!nhms::StopRequested() && Clock::now() < end) {
      transport.HandleFor(std::chrono::ceil<std::chrono::milliseconds>(
          std::min<Clock::duration>(end - Clock::now(), kRefreshPeriod)));
    }
    view.elapsed_s = elapsed_s();
    std::fputs(nhms::RenderSpyTable(view, statistics.Snapshot(WallUtime())).c_str(), stdout);
    return nhms::kExitOk;
  }

  if (isatty(STDOUT_FILENO) != 1) {
    throw nhms::InputError(
        "the live view needs a terminal on stdout; give --duration S for one "
        "snapshot");
  }
  LiveTerminal terminal;
  Clock::time_point next_refresh = start;
  for (bool quit = false; !quit && !nhms::StopRequested();) {
    const Clock::time_point now = Clock::now();
    if (now >= next_refresh) {
      std::vector<nhms::ChannelSnapshot> channels = statistics.Snapshot(WallUtime());
      for (const char key : terminal.ReadKeys()) {
        if (key == 'q') quit = true;
        if (key == 'n' || key == 'j' || key == 'B' || key == '\t') {
          view.selected = CycleChannel(channels, view.selected, +1);
        }
        if (key == 'p' || key == 'k' || key == 'A') {
          view.selected = CycleChannel(channels, view.selected, -1);
        }
      }
      if (view.selected.empty() && !channels.empty()) view.selected = channels.front().channel;
      view.elapsed_s = elapsed_s();
      std::string text = nhms::RenderSpyTable(view, channels);
      text += terminal.keys() ? "\nn/down: next channel  p/up: previous  q: quit\n"
                              : "\nCtrl-C: quit\n";
      terminal.Show(text);
      next_refresh = now + kRefreshPeriod;
      continue;
    }
    transport.HandleFor(std::chrono::ceil<std::chrono::milliseconds>(next_refresh - now));
  }
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  nhms::InstallStopSignals();  // Ctrl-C ends the view (after LCM's wait, not inside it)
  return nhms::RunProgram("nhms-spy", [&] {
    Options options;
    CLI::App app{"nhms-spy: every LCM channel with type, count, rate, jitter and latest fields"};
    app.add_option("--lcm-url", options.url, "LCM url")->capture_default_str();
    app.add_option("--channel-prefix", options.prefix,
                   "only the channels of one experiment, e.g. NHMS_ (default: every channel)");
    app.add_option("--channel", options.channel,
                   "channel whose latest fields are shown (live view: n/p to cycle)");
    app.add_option("--duration", options.duration_s,
                   "s: listen this long, print one snapshot and exit (0: live view until q)")
        ->capture_default_str();
    app.add_option("--window", options.window_s, "s: sliding window of rate and jitter")
        ->capture_default_str();
    nhms::ParseCommandLine(app, argc, argv);
    nhms::RequireFlagRange("--duration", options.duration_s, 0, nhms::kMaxFlagDurationS,
                           "s (0: live view)");
    nhms::RequireFlagRange("--window", options.window_s, 0.01, 3600, "s");
    return Run(options);
  });
}

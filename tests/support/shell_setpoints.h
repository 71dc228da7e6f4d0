#pragma once
// Setpoints typed from a shell into a running rig, timed on the rig's own clock: each step runs
// nhms-setpoint once the step before has been on the setpoint channel for its hold (simulated
// seconds). Starting a program can take a good part of a second on a busy machine, most of a
// short run at --realtime-factor 4; counting each hold from the setpoints' receipt keeps it as
// long as the test asked.

#include <cstdint>
#include <string>
#include <vector>

namespace nhms::test {

class ShellSetpoints {
 public:
  struct Step {
    std::vector<std::string> millimetres;  // one nhms-setpoint run each, in this order
    double hold_s;                         // simulated time before the next step (or the end)
    int exit_code = 0;                     // what each of its runs exits with (2: refused)
  };

  // The first step once the sim's clock passes `first_after_s`.
  ShellSetpoints(std::string lcm_url, std::vector<Step> steps, double first_after_s);

  // Given the newest plant time and how many setpoint messages the test has seen on the
  // channel: runs the next step when it is due. True once the last step has been held.
  bool Advance(double sim_t, std::int64_t setpoints_seen);

  // The plant time at which step `i`'s setpoints had all been seen.
  double seen_at(std::size_t i) const { return seen_at_.at(i); }
  std::size_t steps_seen() const { return seen_at_.size(); }
  // What each nhms-setpoint run printed, in order: its answer on stdout, a refusal on stderr.
  const std::vector<std::string>& said() const { return said_; }

 private:
  std::string url_;
  std::vector<Step> steps_;
  std::size_t next_ = 0;            // the next step to send
  std::int64_t expected_seen_ = 0;  // setpoint messages sent so far
  bool in_flight_ = false;          // the last step's setpoints not all seen yet
  double due_s_;                    // when the next step (or the end) is due
  std::vector<double> seen_at_;
  std::vector<std::string> said_;
};

}  // namespace nhms::test

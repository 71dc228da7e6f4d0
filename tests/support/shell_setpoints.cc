#include "support/shell_setpoints.h"

#include <utility>

#include <gtest/gtest.h>

#include "support/background_program.h"

namespace nhms::test {

ShellSetpoints::ShellSetpoints(std::string lcm_url, std::vector<Step> steps, double first_after_s)
    : url_(std::move(lcm_url)), steps_(std::move(steps)), due_s_(first_after_s) {}

bool ShellSetpoints::Advance(double sim_t, std::int64_t setpoints_seen) {
  if (in_flight_ && setpoints_seen >= expected_seen_) {
    in_flight_ = false;
    seen_at_.push_back(sim_t);
    due_s_ = sim_t + steps_[next_ - 1].hold_s;
  }
  if (in_flight_ || sim_t < due_s_) return false;
  if (next_ == steps_.size()) return true;
  for (const std::string& mm : steps_[next_].millimetres) {
    const ProgramResult r = RunToEnd(BinPath("nhms-setpoint"), {mm, "--lcm-url", url_});
    EXPECT_EQ(r.status.code, steps_[next_].exit_code) << "nhms-setpoint " << mm << ": " << r.err;
    said_.push_back(r.out + r.err);
    ++expected_seen_;
  }
  ++next_;
  in_flight_ = true;
  return false;
}

}  // namespace nhms::test

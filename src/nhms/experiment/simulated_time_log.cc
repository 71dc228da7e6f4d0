#include "nhms/experiment/simulated_time_log.h"

#include "nhms/transport/messages.h"

namespace nhms {

std::function<void(const RawMessage&, double)> SimulatedTimeLog::Tap() {
  return [this](const RawMessage& message, double t_s) {
    last_us_ = run_start_us_ + ToUtime(t_s);
    log_.WriteBytes(message.channel, last_us_, message.data, message.size);
  };
}

void SimulatedTimeLog::EndRun() {
  run_start_us_ = last_us_;
  log_.Flush();
}

}  // namespace nhms

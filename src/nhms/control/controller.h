#pragma once
// A position controller: one update per control period, from the measurement and the filtered
// reference at t_k to the command held over [t_k, t_k+1).

#include <array>
#include <string>

#include "nhms/control/trajectory.h"
#include "nhms/core/signals.h"

namespace nhms {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual const std::string& name() const = 0;  // "casc-lugre", "casc", "pi", "bs2"
  virtual void Reset() = 0;
  virtual ControlOutput Update(const SensorSample& sensor, const Reference& reference) = 0;
  // The same update, bit for bit, run on CountingScalar: it adds its operations to
  // op_count_tally (control/op_count.h).
  virtual ControlOutput CountedUpdate(const SensorSample& sensor, const Reference& reference) = 0;
  virtual const ControllerState& state() const = 0;
  // The plant takes the desired load pressure itself (--ideal-inner-loop), valve and chambers
  // bypassed: a controller that learns its inner loop from them stops learning (for the rest
  // of its life; Reset keeps it). Others ignore it.
  virtual void BypassInnerLoop() {}
};

}  // namespace nhms

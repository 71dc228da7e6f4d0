#pragma once
// The cascades' hold at rest (docs/control.md "Quiet at rest"): once the reference stands still
// and the position error is inside a small zone, every integrating state of the outer loop (the
// adapted estimates, the bias, the LuGre bristle observers) holds, so nothing ramps the load
// pressure through the spool's overlap and the Stribeck drop; the hold releases when the error
// leaves a wider zone or the reference moves. The pressure loop runs on (its integral holds p_L
// against the leakage), slowed by `integral_share`. Near the target but not holding, the pressure
// PID's command steps across what is left of the spool's overlap in the direction p_L must go
// (AdaptivePressureLoop::Command), instead of its integral ramping through it. And near it the
// loop, once settled there, feeds back what the sensors' noise moves least: the velocity from
// the position's difference over the period, the load pressure from an observer on the chamber
// model (load_pressure_observer.h).

#include <algorithm>
#include <cmath>

namespace nhms {

struct RestHoldSettings {
  double zone = 0;            // m: |z1| within which the hold engages (0: never)
  double release = 0;         // m: |z1| beyond which it releases (>= zone)
  double reference_rate = 0;  // m/s: |dy_r| at or below which the reference stands still
  double approach = 0;        // m: |z1| within which, standing still, the PID steps the overlap
  double integral_share = 1;  // the pressure PID's K_I factor while holding
  double overlap_step = 0;    // V: the valve's overlap x_ov u_max (nominal_hydraulics), near
  double overlap_blend = 0;   // Pa: p_Ld - p_L over which the step blends in (0: no step)
  // Settled (near for settle_periods updates in a row): the share of the velocity taken from
  // the position's difference over the period (the rest the velocity sensor's), and how fast
  // the PID's p_L estimate follows its sensor.
  int settle_periods = 0;
  double difference_velocity = 0;     // 0 .. 1
  double pressure_observer_rate = 0;  // 1/s (load_pressure_observer.h; 0: the sensor as is)
};

class RestHold {
 public:
  explicit RestHold(const RestHoldSettings& settings) : settings_(settings) {}

  // One sample: the position error z1 (m) and the reference's rate dy_r (m/s); true while
  // holding.
  bool Update(double z1, double reference_rate) {
    const bool still = std::fabs(reference_rate) <= settings_.reference_rate;
    near_ = still && std::fabs(z1) <= settings_.approach;
    // Counted up to the settle time only: a rig at rest for months does not overflow it.
    near_for_ = near_ ? std::min(near_for_ + 1, settings_.settle_periods) : 0;
    if (!still || std::fabs(z1) > settings_.release) {
      holding_ = false;
    } else if (std::fabs(z1) <= settings_.zone) {
      holding_ = true;
    }
    return holding_;
  }
  void Reset() {
    near_ = holding_ = false;
    near_for_ = 0;
  }
  // The reference stands still and the load is within `approach` of it.
  bool near() const { return near_; }
  bool holding() const { return holding_; }
  // Near for settle_periods updates in a row: what is left is the sensors' noise, not a motion
  // still ringing out (a load that swings through the approach zone never settles).
  bool settled() const { return near_ && near_for_ >= settings_.settle_periods; }
  double integral_share() const { return holding_ ? settings_.integral_share : 1.0; }
  // Near the target, not holding, and a step configured: the overlap is stepped.
  bool steps_overlap() const { return near_ && !holding_ && settings_.overlap_blend > 0; }
  const RestHoldSettings& settings() const { return settings_; }

 private:
  RestHoldSettings settings_;
  bool near_ = false;
  bool holding_ = false;
  int near_for_ = 0;  // updates near in a row, up to settle_periods
};

}  // namespace nhms

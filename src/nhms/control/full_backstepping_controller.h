#pragma once
// "bs2", the seed's comparison (Choux and Hovland 2010, re-derived in docs/bs2.md): adaptive
// backstepping in five steps from the load position to the valve voltage (position, velocity,
// load pressure, valve flow, spool rate), adaptive to theta = k/M by Krstic's tuning functions,
// linear viscous friction. The spool is not measured: its position and rate are propagated
// with the exact zero-order-hold model of the spool, driven by the voltage applied.

#include <string>

#include "nhms/control/controller.h"
#include "nhms/control/estimate_bounds.h"
#include "nhms/control/full_backstepping_parameters.h"

namespace nhms {

struct FullBacksteppingSettings {
  FullBacksteppingParameters law;  // design model (starred) and gains
  double theta_prior = 0;          // k*/M*, 1/s^2: theta_hat at t = 0
  Interval theta_box;              // projection box of theta_hat, 1/s^2
  double adaptation_stroke = 0;    // |y| beyond which theta_hat is frozen, m
  double period = 0;               // its own control period, s
};

class FullBacksteppingController : public Controller {
 public:
  explicit FullBacksteppingController(const FullBacksteppingSettings& settings);

  const std::string& name() const override;
  void Reset() override;
  // The law at t_k; the voltage is clamped to +-u_max; then theta_hat advances by explicit
  // Euler and is projected onto its box (held while the valve saturates or the load is near an
  // end stop), and the spool estimate advances over the period with the clamped voltage.
  ControlOutput Update(const SensorSample& sensor, const Reference& reference) override;
  ControlOutput CountedUpdate(const SensorSample& sensor, const Reference& reference) override;
  const ControllerState& state() const override { return state_; }

  double theta_hat() const { return theta_hat_; }      // k/M, 1/s^2
  double spool_position() const { return spool_[0]; }  // x_v, normalised
  double spool_rate() const { return spool_[1]; }      // w_v, 1/s
  const FullBacksteppingSettings& settings() const { return settings_; }

 private:
  template <typename S>
  ControlOutput UpdateOn(const SensorSample& sensor, const Reference& reference);

  FullBacksteppingSettings settings_;
  // Exact ZOH of the spool over one period: spool_k+1 = spool_a_ spool_k + spool_b_ u_k.
  double spool_a_[2][2];
  double spool_b_[2];
  double theta_hat_ = 0;
  double spool_[2] = {0, 0};
  ControllerState state_;
};

}  // namespace nhms

#include "nhms/analysis/pressure_operating_point.h"

#include <cmath>

#include <Eigen/Dense>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/plant/hydraulic_actuator.h"

namespace nhms {

PressureOperatingPoint TrimPressureLoop(const PlantParameters& plant, const std::string& name,
                                        double y, double v, double p_l, double edge_opening) {
  const HydraulicEquations equations(plant);
  const double flow = plant.area * v + plant.leakage * p_l;  // into A and out of B, m^3/s
  PressureOperatingPoint op{name, y, v, p_l, 0, 0, 0, false};
  const double mean = plant.supply_pressure / 2;
  if (flow == 0) {
    op.x_v = plant.overlap + edge_opening;
    op.p_a = mean + p_l / 2;
    op.p_b = mean - p_l / 2;
    return op;
  }
  // Newton on (x_v, p_mean); the start is the opening that passes `flow` at p_S / 2 +- p_L / 2.
  const double rated = plant.flow_gain * std::sqrt(plant.supply_pressure / 2);
  Eigen::Vector2d x(std::copysign(plant.overlap + std::abs(flow) / rated, flow), mean);
  auto residual = [&](const Eigen::Vector2d& s) {
    return Eigen::Vector2d(equations.FlowA(s(0), s(1) + p_l / 2) - flow,
                           equations.FlowB(s(0), s(1) - p_l / 2) + flow);
  };
  const Eigen::Vector2d step(1e-7, 1.0);  // spool (normalised), Pa
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Vector2d r = residual(x);
    if (r.norm() <= 1e-12 * rated) break;
    Eigen::Matrix2d jacobian;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d h = Eigen::Vector2d::Zero();
      h(j) = step(j);
      jacobian.col(j) = (residual(x + h) - residual(x - h)) / (2 * step(j));
    }
    x -= jacobian.partialPivLu().solve(r);
  }
  if (!(residual(x).norm() <= 1e-9 * rated) || std::abs(x(0)) >= 1) {
    throw RuntimeFault("operating point '" + name + "': the valve cannot pass " +
                       FormatNumber(flow) + " m^3/s at p_L " + FormatNumber(p_l) + " Pa");
  }
  op.x_v = x(0);
  op.p_a = x(1) + p_l / 2;
  op.p_b = x(1) - p_l / 2;
  op.steady = true;
  return op;
}

}  // namespace nhms

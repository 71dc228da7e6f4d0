#pragma once
// The valve and chambers linearised about an operating point, by central differences of the
// plant's own rates: HydraulicActuator::Evaluate, the function MuJoCo's RK4 calls, on an mjData
// of the plant's model. The load's position and velocity are held (the load clamped, or heavy).
//
//   d/dt [x_v, w_v, p_A, p_B] = A dx + B du,   dp_L = C dx

#include <Eigen/Dense>

#include "nhms/analysis/pressure_operating_point.h"
#include "nhms/plant/plant.h"

namespace nhms {

struct LinearPressurePlant {
  Eigen::Matrix4d a;     // 1/s etc., states x_v, w_v, p_A, p_B
  Eigen::Vector4d b;     // per volt
  Eigen::RowVector4d c;  // p_L = p_A - p_B
  // Estimated relative error of the Jacobian: for each column, |J_h - J_2h| / (3 |J_h|) (the
  // truncation error of a central difference at step h), the largest over the columns.
  double relative_error = 0;
};

LinearPressurePlant LinearisePressurePlant(const Plant& plant, const PressureOperatingPoint& op);

}  // namespace nhms

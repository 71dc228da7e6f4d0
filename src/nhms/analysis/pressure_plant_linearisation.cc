#include "nhms/analysis/pressure_plant_linearisation.h"

#include <memory>
#include <vector>

#include "nhms/plant/hydraulic_actuator.h"

namespace nhms {
namespace {

// Steps of the central differences: small against the scales the rates vary on (the overlap
// edge is >= 1e-4 away in x_v, the orifice root is smooth over p_tr = 1 bar), large against the
// rounding of rates of order 1e8 Pa/s.
constexpr double kSpoolStep = 1e-5;      // normalised
constexpr double kSpoolRateStep = 1e-2;  // 1/s
constexpr double kPressureStep = 1e3;    // Pa
constexpr double kVoltageStep = 1e-3;    // V

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

class Rates {
 public:
  Rates(const Plant& plant, const PressureOperatingPoint& op)
      : model_(plant.model()),
        actuator_(
            HydraulicActuator::Create(model_, plant.parameters(), plant.parts(), plant.source())),
        data_(mj_makeData(model_)),
        act_dot_(model_->na, 0.0) {
    const int joint = plant.parts().joint;
    data_->qpos[model_->jnt_qposadr[joint]] = op.y;
    data_->qvel[model_->jnt_dofadr[joint]] = op.v;
    for (int id : actuator_->actuators()) index_.push_back(ActivationIndex(model_, id));
  }

  // d/dt [x_v, w_v, p_A, p_B] at state x and voltage u.
  Eigen::Vector4d operator()(const Eigen::Vector4d& x, double u) const {
    actuator_->SetState(data_.get(), {x(0), x(1), x(2), x(3)});
    data_->ctrl[actuator_->spool_actuator()] = u;
    actuator_->Evaluate(data_.get(), act_dot_.data());
    Eigen::Vector4d rate;
    for (int i = 0; i < 4; ++i) rate(i) = act_dot_[index_[i]];
    return rate;
  }

 private:
  const mjModel* model_;
  std::unique_ptr<HydraulicActuator> actuator_;
  std::unique_ptr<mjData, DataDeleter> data_;
  mutable std::vector<mjtNum> act_dot_;
  std::vector<int> index_;  // in d->act, in the order of HydraulicActuator::State
};

// Columns: the four states, then the voltage.
Eigen::Matrix<double, 4, 5> Jacobian(const Rates& rates, const Eigen::Vector4d& x, double u,
                                     double scale) {
  const double steps[5] = {kSpoolStep, kSpoolRateStep, kPressureStep, kPressureStep, kVoltageStep};
  Eigen::Matrix<double, 4, 5> j;
  for (int col = 0; col < 5; ++col) {
    const double h = scale * steps[col];
    Eigen::Vector4d dx = Eigen::Vector4d::Zero();
    double du = 0;
    (col < 4 ? dx(col) : du) = h;
    j.col(col) = (rates(x + dx, u + du) - rates(x - dx, u - du)) / (2 * h);
  }
  return j;
}

}  // namespace

LinearPressurePlant LinearisePressurePlant(const Plant& plant, const PressureOperatingPoint& op) {
  const Rates rates(plant, op);
  const Eigen::Vector4d x(op.x_v, 0, op.p_a, op.p_b);
  const double u = op.x_v * plant.parameters().u_max;
  const Eigen::Matrix<double, 4, 5> fine = Jacobian(rates, x, u, 1);
  const Eigen::Matrix<double, 4, 5> coarse = Jacobian(rates, x, u, 2);
  LinearPressurePlant linear;
  linear.a = fine.leftCols<4>();
  linear.b = fine.col(4);
  linear.c << 0, 0, 1, -1;
  for (int col = 0; col < 5; ++col) {
    const double size = fine.col(col).norm();
    if (size > 0) {
      linear.relative_error =
          std::max(linear.relative_error, (fine.col(col) - coarse.col(col)).norm() / (3 * size));
    }
  }
  return linear;
}

}  // namespace nhms

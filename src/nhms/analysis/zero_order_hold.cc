#include "nhms/analysis/zero_order_hold.h"

#include <unsupported/Eigen/MatrixFunctions>

namespace nhms {

DiscreteSystem ZeroOrderHold(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double period_s) {
  const Eigen::Index n = a.rows(), m = b.cols();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = a * period_s;
  augmented.topRightCorner(n, m) = b * period_s;
  const Eigen::MatrixXd transition = augmented.exp();
  return {transition.topLeftCorner(n, n), transition.topRightCorner(n, m)};
}

}  // namespace nhms

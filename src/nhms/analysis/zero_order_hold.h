#pragma once
// Exact discretisation of a continuous linear system for an input held over each period (the
// zero-order hold of the loop, docs/control.md "Timing"): x_{k+1} = A_d x_k + B_d u_k.

#include <Eigen/Dense>

namespace nhms {

struct DiscreteSystem {
  Eigen::MatrixXd a;  // A_d = exp(A T)
  Eigen::MatrixXd b;  // B_d = int_0^T exp(A s) ds B
};

// dx/dt = a x + b u with u held over `period_s`: both matrices from one matrix exponential of
// [[A, B], [0, 0]] T (exact also for a singular A, e.g. an integrator).
DiscreteSystem ZeroOrderHold(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double period_s);

}  // namespace nhms

#pragma once
// Cost per control law (seed Table 3): a scalar that carries a double and counts
// every arithmetic operation and elementary function call made on it. The controllers' updates
// are templates on their scalar, so the same code runs on double (the real loop) and on this
// (nhms-run --count-ops), with the same results bit for bit.
//
// What counts: an operation with at least one operand of this type, i.e. one that involves a
// measurement, the reference or the controller's state. Operations among constants (gains,
// model values) stay double and are not counted: a compiler or a careful hand folds them.
// Unary minus, comparisons, min/max/clamp and assignments are not counted.

#include <cmath>
#include <cstdint>

namespace nhms {

struct OpCount {
  std::int64_t mul_div = 0;    // multiplications and divisions
  std::int64_t add_sub = 0;    // additions and subtractions
  std::int64_t functions = 0;  // exp, expm1, fabs, sqrt, tanh

  OpCount& operator+=(const OpCount& o) {
    mul_div += o.mul_div;
    add_sub += o.add_sub;
    functions += o.functions;
    return *this;
  }
};

// An OpCount averaged over a run's updates.
struct OpsPerUpdate {
  double mul_div = 0, add_sub = 0, functions = 0;
};

// The running tally of this thread: every CountingScalar operation adds to it.
inline thread_local OpCount op_count_tally;

class CountingScalar {
 public:
  CountingScalar() = default;
  CountingScalar(double v) : v_(v) {}  // NOLINT: constants mix in as in double code
  double value() const { return v_; }

  friend CountingScalar operator+(const CountingScalar& a, const CountingScalar& b) {
    ++op_count_tally.add_sub;
    return a.v_ + b.v_;
  }
  friend CountingScalar operator-(const CountingScalar& a, const CountingScalar& b) {
    ++op_count_tally.add_sub;
    return a.v_ - b.v_;
  }
  friend CountingScalar operator*(const CountingScalar& a, const CountingScalar& b) {
    ++op_count_tally.mul_div;
    return a.v_ * b.v_;
  }
  friend CountingScalar operator/(const CountingScalar& a, const CountingScalar& b) {
    ++op_count_tally.mul_div;
    return a.v_ / b.v_;
  }
  friend CountingScalar operator-(const CountingScalar& a) { return -a.v_; }
  CountingScalar& operator+=(const CountingScalar& b) { return *this = *this + b; }
  CountingScalar& operator-=(const CountingScalar& b) { return *this = *this - b; }
  CountingScalar& operator*=(const CountingScalar& b) { return *this = *this * b; }
  CountingScalar& operator/=(const CountingScalar& b) { return *this = *this / b; }

  friend bool operator<(const CountingScalar& a, const CountingScalar& b) { return a.v_ < b.v_; }
  friend bool operator>(const CountingScalar& a, const CountingScalar& b) { return a.v_ > b.v_; }
  friend bool operator<=(const CountingScalar& a, const CountingScalar& b) { return a.v_ <= b.v_; }
  friend bool operator>=(const CountingScalar& a, const CountingScalar& b) { return a.v_ >= b.v_; }

  friend CountingScalar exp(const CountingScalar& a) { return Function(std::exp(a.v_)); }
  friend CountingScalar expm1(const CountingScalar& a) { return Function(std::expm1(a.v_)); }
  friend CountingScalar fabs(const CountingScalar& a) { return Function(std::fabs(a.v_)); }
  friend CountingScalar sqrt(const CountingScalar& a) { return Function(std::sqrt(a.v_)); }
  friend CountingScalar tanh(const CountingScalar& a) { return Function(std::tanh(a.v_)); }

 private:
  static CountingScalar Function(double result) {
    ++op_count_tally.functions;
    return result;
  }
  double v_ = 0;
};

// The double inside a scalar of either kind, for storing results in the controller's state.
inline double ValueOf(double x) { return x; }
inline double ValueOf(const CountingScalar& x) { return x.value(); }

}  // namespace nhms

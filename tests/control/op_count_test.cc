#include "nhms/control/op_count.h"

#include <cmath>

#include <gtest/gtest.h>

namespace nhms {
namespace {

// Counted the way the laws are run: on the scalar, with constants as doubles.
template <typename S>
S SmallExpression(const S& x, const S& y, double k) {
  using std::exp;
  using std::fabs;
  using std::sqrt;
  const double folded = 2 * k;  // constants only: folded, not counted
  return k * x * y / (1.0 + y * y) + sqrt(fabs(x - y)) * folded + exp(-x) * 0.5;
}

TEST(OpCount, CountsAHandCountedExpression) {
  // By hand: mul/div k*x, *y, y*y, /, sqrt(..)*folded, exp(..)*0.5 = 6; add/sub 1 + y*y,
  // x - y, and the two + = 4; functions sqrt, fabs, exp = 3; -x is free.
  // Read at run time, so that neither side is folded by the compiler: its exp is correctly
  // rounded, the library's (chosen for the CPU at load time) need not be.
  volatile double at_run_time[] = {0.3, -1.2};
  const double x = at_run_time[0], y = at_run_time[1];
  const OpCount before = op_count_tally;
  const CountingScalar r = SmallExpression<CountingScalar>(x, y, 5.0);
  const OpCount after = op_count_tally;
  EXPECT_EQ(after.mul_div - before.mul_div, 6);
  EXPECT_EQ(after.add_sub - before.add_sub, 4);
  EXPECT_EQ(after.functions - before.functions, 3);
  EXPECT_EQ(r.value(), SmallExpression<double>(x, y, 5.0));  // bit for bit
}

TEST(OpCount, ComparisonsAndNegationAreFree) {
  const OpCount before = op_count_tally;
  const CountingScalar a = 2.0, b = -a;
  const bool less = b < a && a >= 2.0;
  const OpCount after = op_count_tally;
  EXPECT_TRUE(less);
  EXPECT_EQ(after.mul_div, before.mul_div);
  EXPECT_EQ(after.add_sub, before.add_sub);
  EXPECT_EQ(after.functions, before.functions);
}

}  // namespace
}  // namespace nhms

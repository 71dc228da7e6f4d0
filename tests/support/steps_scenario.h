#pragma once
// config/scenarios/steps.csv as the tests check it: 0 -> 45 -> 5 -> -40 -> 0 mm, 2 s each,
// every step settled after 1 s.

#include <string>

namespace nhms::test {

inline constexpr double kStepTimes[] = {0, 2, 4, 6, 8, 10};  // s: each row's t, then the end
inline constexpr double kStepTargets[] = {0, 0.045, 0.005, -0.040, 0};  // m
inline constexpr double kSettlingTime = 1.0;                            // s after each step

// m, the largest |y - r| over [t_i + 1 s, t_i+1). 0.1 mm for the controllers that compensate
// friction or integrate the position error: casc and casc-lugre through their bias estimate
// (docs/control.md "The bias"; casc 0.073 mm, measured). bs2 does neither: at rest its
// outer loop (viscous friction only, L1 = L2 = 70) pushes less than the LuGre static friction
// (F_s = 200 N) near the target, and it stops 0.48 mm off (measured).
inline double SettledWithin(const std::string& controller) {
  if (controller == "bs2") return 6e-4;
  return 1e-4;
}

}  // namespace nhms::test

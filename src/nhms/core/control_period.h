#pragma once
// nhms's control period where nothing else says one: the seed paper's 200 Hz loop. The library's
// option structs take it from here and the programs take their flag defaults from those, so one
// edit changes every program (tests/apps/flag_defaults_test.cc). A run's own period is its config's
// control_period (config/controllers.yaml), which nhms-run hands to its children exactly.

namespace nhms {

inline constexpr double kDefaultControlPeriodS = 0.005;  // s: 200 Hz

}  // namespace nhms

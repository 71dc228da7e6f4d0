#pragma once
// A spec turned into its runs, in row order (case, then controller, then scenario), with every
// input checked before the first run starts: a sweep never stops halfway on a typo.

#include <vector>

#include "nhms/sweep/sweep_run.h"
#include "nhms/sweep/sweep_spec.h"

namespace nhms {

// duration_s > 0 replaces the spec's duration; config_overrides (--set KEY=VALUE) change the
// spec's controller config for every run. InputError naming the spec file and what is
// wrong: an unknown controller or scenario, an open-ended scenario without a duration, a case
// whose plant the model refuses (unknown parameter, value out of range).
std::vector<SweepRun> PlanRuns(const SweepSpec& spec, double duration_s,
                               const std::vector<std::string>& config_overrides = {});

}  // namespace nhms

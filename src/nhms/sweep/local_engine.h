#pragma once
// Runs a sweep's runs on this machine's cores: a pool of threads, each run with a Plant and a
// control node of its own (MuJoCo's callbacks reach each plant through the per-model registry,
// so plants in several threads do not meet).

#include <functional>
#include <vector>

#include "nhms/control/controller_config.h"
#include "nhms/sweep/sweep_row.h"
#include "nhms/sweep/sweep_run.h"

namespace nhms {

// The rows in the order of `runs` whatever `jobs` (>= 1 threads). The first exception, in run
// order, is rethrown once every thread has stopped. `on_run_done` (if any) is called after each
// run, from the thread that ran it.
std::vector<SweepRow> RunLocally(const std::vector<SweepRun>& runs, const ControllerConfig& config,
                                 int jobs, const std::function<void()>& on_run_done = {});

}  // namespace nhms

#pragma once
// Runs a sweep's runs on Dask's distributed scheduler, for a sweep that outgrows one machine.
// nhms-sweep decides the runs and orders the rows; the engine only runs them: the runs go to
// scripts/sweep_dask.py as JSON lines, which submits one task per run, each task running
// `nhms-sweep --run-case JSON` and returning its JSON row.
//
// Why Dask: it is in Debian (python3-distributed, installed by scripts/setup), it starts a local
// cluster by itself when given no scheduler address and joins a real one when given one, and a
// sweep is a pure task farm (independent runs, small results), which is what its futures do
// without any code of the project's own for scheduling, retries or worker loss.

#include <string>
#include <vector>

#include "nhms/sweep/sweep_row.h"
#include "nhms/sweep/sweep_run.h"

namespace nhms {

struct DaskOptions {
  std::string scheduler;     // "tcp://host:8786"; empty: a LocalCluster on loopback
  int local_workers = 1;     // the LocalCluster's single-threaded worker processes
  std::string sweep_binary;  // nhms-sweep, at the same path on every worker
};

// The rows in the order of `runs`. RuntimeFault with what the driver said last if it fails.
std::vector<SweepRow> RunOnDask(const std::vector<SweepRun>& runs, const DaskOptions& options);

}  // namespace nhms

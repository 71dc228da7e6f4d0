#pragma once
// The files and folders a program will write, checked before any work starts (docs/interfaces.md:
// every flag checked up front), so a run never ends in a failed write after minutes of work, and
// never writes over one of its inputs (core/output_file.h).

#include <string>
#include <vector>

#include "nhms/core/output_file.h"

namespace nhms {

// `dir` (the value of `flag`, e.g. "--plot") exists as a directory afterwards. InputError naming
// the flag and the path when it exists as something else or cannot be created.
void PrepareOutputDirectory(const std::string& flag, const std::string& dir);

// What WriteTraceOutputs(traces, csv_path, plot_dir) will write, checked against the run's inputs
// and its other outputs (CheckOutputPath): --csv, and --plot's trace.csv when there is no --csv.
// Creates plot_dir (PrepareOutputDirectory). The outputs checked, for the next check.
std::vector<NamedPath> CheckTraceOutputs(const std::string& csv_path, const std::string& plot_dir,
                                         const std::vector<NamedPath>& inputs,
                                         std::vector<NamedPath> other_outputs = {});

// The files a command line reads, as inputs named by `flag`: its program (as PATH finds it when
// the first word has no '/') and every argument that names an existing file (a script).
std::vector<NamedPath> CommandFileInputs(const std::string& flag,
                                         const std::vector<std::string>& command);

}  // namespace nhms

#pragma once
// Shared by the bad-input suite: running the real programs from NHMS_BIN_DIR and judging what
// they said. Model and file helpers come from tests/plant/plant_test_support.h.

#include <string>
#include <vector>

#include "../plant/plant_test_support.h"

namespace nhms::robustness {

using nhms::testing::ProgramRun;

// Runs NHMS_BIN_DIR/program with `args` to its end; stdout and stderr captured.
ProgramRun RunProgram(const std::string& program, const std::vector<std::string>& args);

// Fails unless the run exited with `code` and printed exactly one line on stderr,
// "PROGRAM: ...", containing every fragment.
void ExpectOneLineError(const ProgramRun& run, const std::string& program, int code,
                        const std::vector<std::string>& fragments);

}  // namespace nhms::robustness

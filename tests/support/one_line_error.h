#pragma once
// How a program refuses bad input: one line on stderr naming the thing, and an exit code.

#include <string>
#include <vector>

#include "support/background_program.h"

namespace nhms::test {

// Fails unless the run exited with `code` and printed exactly one line on stderr,
// "PROGRAM: ...", containing every fragment.
void ExpectOneLineError(const ProgramResult& run, const std::string& program, int code,
                        const std::vector<std::string>& fragments);

}  // namespace nhms::test

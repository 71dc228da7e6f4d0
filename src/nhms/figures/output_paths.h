#pragma once
// The files and folders a program will write, checked before any work starts (docs/interfaces.md:
// every flag checked up front), so a run never ends in a failed write after minutes of work.

#include <string>

namespace nhms {

// `dir` (the value of `flag`, e.g. "--plot") exists as a directory afterwards. InputError naming
// the flag and the path when it exists as something else or cannot be created.
void PrepareOutputDirectory(const std::string& flag, const std::string& dir);

// InputError when `output` (the value of output_flag) is the file `input` (of input_flag), by
// any path: writing it would destroy the input before it is read.
void RequireDistinctFiles(const std::string& input_flag, const std::string& input,
                          const std::string& output_flag, const std::string& output);

}  // namespace nhms

#pragma once

#include <string>

namespace nhms::test {

// The whole file as bytes; empty if it cannot be read.
std::string ReadFile(const std::string& path);

}  // namespace nhms::test

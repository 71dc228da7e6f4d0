#pragma once
// nhms-run's JSON summary as the program tests read it: run it, and compare two runs' figures of
// merit bit for bit.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/background_program.h"

namespace nhms::test {

// The lines of a text, the last one without its newline counted too.
int CountLines(const std::string& text);

// "exit 0, stderr: ...", for failure messages.
std::string Describe(const ProgramResult& r);

// nhms-run with `args` (which include --json) to its end: expects exit 0 and one line on stdout.
nlohmann::json RunJson(const std::vector<std::string>& args,
                       const std::vector<std::string>& env = {});

// The figures of merit of the two runs, bit for bit (JSON prints doubles round-trip exactly), with
// the transports `a_transport` and `b_transport`.
void ExpectSameFigures(const nlohmann::json& a, const nlohmann::json& b, std::size_t runs,
                       const std::string& a_transport = "lcm",
                       const std::string& b_transport = "inproc");

}  // namespace nhms::test

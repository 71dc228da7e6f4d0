#pragma once
// What every nhms program's main() does around its real work: parse the command line, and turn
// the two kinds of failure into the exit codes and the one-line messages of docs/interfaces.md.
//
//   int main(int argc, char** argv) {
//     return nhms::RunProgram("nhms-sim", [&] {
//       CLI::App app{"..."};
//       ...
//       nhms::ParseCommandLine(app, argc, argv);
//       return Work();
//     });
//   }

#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace nhms {

// Ends the program early with `code` after what it had to say is printed (e.g. --help).
struct ProgramExit {
  int code;
};

// Runs body and returns its exit code. InputError prints "NAME: message" on stderr and gives 2,
// RuntimeFault gives 3, ProgramExit its code. Anything else is a bug (docs/interfaces.md: never
// exit 1): "NAME: bug: an exception escaped: ..." and 3, a fault, since the run did not finish.
// Every documented bad input is an InputError before it gets there
// (tests/robustness/bad_input_test.cc). Messages are printed on one line; with
// $NHMS_DIAGNOSTICS=line as the structured line of core/diagnostic.h, which the parent that asked
// for it reads back as a value. Last, stdout is flushed and checked (FinishStdout): a failed write
// to it, e.g. `--json > /dev/full`, is a fault, exit 3, naming stdout.
int RunProgram(const std::string& name, const std::function<int()>& body);

// The name RunProgram runs under ("nhms-sim"); outside it (a test binary), this executable's
// file name. Library code says who speaks with it, never naming a program itself.
const std::string& ProgramName();

// A note on stderr as "PROGRAM: message" (one line), for what a run goes on after.
void PrintNotice(const std::string& message);

// Parses argv. --help prints the help on stdout and ends the program with 0; any parse error
// (unknown flag, bad value, missing argument) is an InputError with CLI11's message, so it exits
// with 2 rather than CLI11's own codes.
void ParseCommandLine(CLI::App& app, int argc, const char* const* argv);

// After parsing: InputError "FLAG must be RULE (got VALUE)" unless value is finite and ok, e.g.
// RequireFlagValue("--rate", rate_hz, rate_hz > 0, "> 0"). Short, unlike CLI11's range checks,
// whose message prints the whole range of a double.
void RequireFlagValue(const char* flag, double value, bool ok, const char* rule);

// The longest --duration a program takes, s (11.6 days): a rig left running, not forever.
inline constexpr double kMaxFlagDurationS = 1e6;

// Every number flag has both bounds (docs/interfaces.md): InputError "FLAG must be >= LO and <=
// HI UNIT (got VALUE)" unless value is finite and within them.
void RequireFlagRange(const char* flag, double value, double lo, double hi, const char* unit);

}  // namespace nhms

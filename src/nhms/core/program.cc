#include "nhms/core/program.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <exception>
#include <iostream>
#include <new>
#include <utility>

#include <CLI/CLI.hpp>

#include "nhms/core/diagnostic.h"
#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/output_file.h"

namespace nhms {
namespace {

std::string& RunningName() {
  static std::string name = program_invocation_short_name;
  return name;
}

std::string OneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

int Report(const std::string& name, const std::string& message, int code) {
  const Diagnostic diagnostic{code, name, OneLine(message)};
  std::cerr << (StructuredDiagnosticsRequested() ? DiagnosticLine(diagnostic)
                                                 : diagnostic.Text() + "\n")
            << std::flush;
  return code;
}

}  // namespace

const std::string& ProgramName() { return RunningName(); }

void PrintNotice(const std::string& message) {
  std::cerr << ProgramName() << ": " << OneLine(message) << std::endl;
}

int RunProgram(const std::string& name, const std::function<int()>& body) {
  RunningName() = name;
  try {
    int code = kExitOk;
    try {
      code = body();
    } catch (const ProgramExit& exit) {
      code = exit.code;
    }
    // What the program printed is its output too: a write to stdout that failed is a fault.
    FinishStdout();
    return code;
  } catch (const InputError& e) {
    return Report(name, e.what(), kExitBadInput);
  } catch (const RuntimeFault& e) {
    return Report(name, e.what(), kExitFault);
  } catch (const std::bad_alloc&) {
    return Report(name,
                  "bug: out of memory (std::bad_alloc escaped; an input that needs this "
                  "much should have been refused up front)",
                  kExitFault);
  } catch (const std::exception& e) {
    return Report(name, std::string("bug: an exception escaped: ") + e.what(), kExitFault);
  } catch (...) {
    return Report(name, "bug: an exception of unknown type escaped", kExitFault);
  }
}

void ParseCommandLine(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    throw ProgramExit{kExitOk};
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    throw ProgramExit{kExitOk};
  } catch (const CLI::ParseError& e) {
    throw InputError(e.what());
  }
}

void RequireFlagValue(const char* flag, double value, bool ok, const char* rule) {
  if (!std::isfinite(value) || !ok) {
    throw InputError(std::string(flag) + " must be " + rule + " (got " + FormatNumber(value, 6) +
                     ")");
  }
}

void RequireFlagRange(const char* flag, double value, double lo, double hi, const char* unit) {
  const std::string rule =
      ">= " + FormatNumber(lo, 6) + " and <= " + FormatNumber(hi, 6) + " " + unit;
  RequireFlagValue(flag, value, value >= lo && value <= hi, rule.c_str());
}

}  // namespace nhms

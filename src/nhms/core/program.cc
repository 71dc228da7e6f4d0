#include "nhms/core/program.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <iostream>
#include <new>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"

namespace nhms {
namespace {

std::string OneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

int Report(const std::string& name, const std::string& message, int code) {
  std::cerr << name << ": " << OneLine(message) << std::endl;
  return code;
}

}  // namespace

int RunProgram(const std::string& name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ProgramExit& exit) {
    return exit.code;
  } catch (const InputError& e) {
    return Report(name, e.what(), kExitBadInput);
  } catch (const RuntimeFault& e) {
    return Report(name, e.what(), kExitFault);
  } catch (const std::bad_alloc&) {
    return Report(name, "bug: out of memory (std::bad_alloc escaped; an input that needs this "
                        "much should have been refused up front)", kExitFault);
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

}  // namespace nhms

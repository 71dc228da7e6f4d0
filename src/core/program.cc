#include "core/program.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>

#include "core/errors.h"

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
  } catch (const std::exception& e) {
    return Report(name, std::string("internal error: ") + e.what(), 1);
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

}  // namespace nhms

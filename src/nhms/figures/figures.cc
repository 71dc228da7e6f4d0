#include "nhms/figures/figures.h"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>  // environ (_GNU_SOURCE)

#include "nhms/control/controller_registry.h"
#include "nhms/core/errors.h"
#include "nhms/core/project_files.h"

namespace nhms {
namespace {

std::string PlotScript() {
  if (const char* env = std::getenv("NHMS_PLOT_SCRIPT")) return env;
  std::string script = ProjectFile("scripts/plot_run.py");
  if (!std::filesystem::exists(script)) {
    throw InputError(script + " not found (set NHMS_PLOT_SCRIPT)");
  }
  return script;
}

}  // namespace

void PlotFigures(const std::string& trace_csv, const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  const std::string script = PlotScript();
  // Debian's interpreter, where python3-matplotlib is installed (a python3 earlier on PATH, such
  // as a pyenv one, may not have it); NHMS_PYTHON overrides.
  const char* env_python = std::getenv("NHMS_PYTHON");
  const std::string python = env_python ? env_python : "/usr/bin/python3";
  std::vector<std::string> args = {python, script, trace_csv, out_dir};
  // Each controller's colour is the registry's, the same in every plot.
  for (const std::string& name : ControllerNames()) {
    args.push_back("--colour=" + name + "=" + ControllerColour(name));
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw RuntimeFault("cannot start " + python + " for " + script);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw RuntimeFault(script + " failed on " + trace_csv);
  }
}

}  // namespace nhms

// nhms-fmu MODEL.xml OUT.fmu: the plant of an nhms model as an FMI 2.0 co-simulation FMU
// (docs/fmu.md), for Simulink, OpenModelica, Dymola, FMPy and any other FMI importer.

#include <climits>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/fmu/fmu_package.h"

namespace {

std::string OwnPath() {
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) throw nhms::RuntimeFault("cannot find this program's own file (/proc/self/exe)");
  return std::string(path, static_cast<std::size_t>(n));
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-fmu", [&] {
    std::string model, output;
    CLI::App app{"nhms-fmu: an nhms model's plant as an FMI 2.0 co-simulation FMU"};
    app.add_option("MODEL", model, "the MJCF model (e.g. models/nhms.xml)")->required();
    app.add_option("OUT", output, "the FMU to write (e.g. nhms.fmu)")->required();
    nhms::ParseCommandLine(app, argc, argv);
    if (std::filesystem::exists(output) && std::filesystem::exists(model) &&
        std::filesystem::equivalent(output, model)) {
      throw nhms::InputError("OUT " + output + " is the model file itself");
    }
    nhms::PackFmu(model, output, nhms::FmuBinariesDirFor(OwnPath()));
    return nhms::kExitOk;
  });
}

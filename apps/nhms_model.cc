// nhms-model: an MJCF model of the plant from a rig's datasheet figures in their units
// (docs/identification.md). Every derived value is commented with the figure it came from.

#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "nhms/core/errors.h"
#include "nhms/core/output_file.h"
#include "nhms/core/program.h"
#include "nhms/datasheet/datasheet.h"
#include "nhms/datasheet/mjcf_writer.h"

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-model", [&] {
    std::string datasheet_path;
    std::string output_path;
    CLI::App app{"nhms-model: a model of the plant from a datasheet (YAML, figures with units)"};
    app.add_option("DATASHEET", datasheet_path,
                   "the rig's datasheet, e.g. config/datasheets/seed.yaml")
        ->required();
    app.add_option("-o,--output", output_path, "the MJCF model to write; default: stdout");
    nhms::ParseCommandLine(app, argc, argv);
    if (!output_path.empty())
      nhms::CheckOutputPath({"-o", output_path}, {{"DATASHEET", datasheet_path}});
    // Read and checked whole before the output is created: a refused sheet leaves no file.
    const std::string mjcf = nhms::WriteMjcf(nhms::ReadDatasheet(datasheet_path));
    if (output_path.empty()) {
      std::cout << mjcf;
      return nhms::kExitOk;
    }
    nhms::OutputFile out(output_path);
    std::fputs(mjcf.c_str(), out.stream());
    out.Commit();
    return nhms::kExitOk;
  });
}

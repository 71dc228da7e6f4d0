// nhms-identify: model parameters fitted to a recorded experiment (docs/identification.md): the
// plant of START.xml replayed under the record's voltages, the named parameters moved by Ceres
// until the simulated position and pressures match the measured ones. Writes the fitted model and
// a report (values with intervals, correlations, NRMSE on the fitting and a validation record,
// plots).

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>  // environ (_GNU_SOURCE)

#include "nhms/core/errors.h"
#include "nhms/core/output_file.h"
#include "nhms/core/program.h"
#include "nhms/core/project_files.h"
#include "nhms/identification/fit.h"
#include "nhms/identification/fitted_model.h"
#include "nhms/identification/identification_report.h"
#include "nhms/identification/record.h"
#include "nhms/identification/replay.h"

namespace {

struct Options {
  std::string record_path;
  std::string validation_path;
  std::string model_path;
  std::string fit;  // NAME,NAME,...
  std::string output_path;
  std::string report_dir;
  std::string bounds = "0.2,5";
  std::string signals = "y,p_a,p_b";
  int max_iterations = 40;
  bool json = false;
};

std::vector<std::string> SplitComma(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) throw nhms::InputError("--fit: an empty name in '" + text + "'");
    out.push_back(item);
  }
  return out;
}

void ParseBounds(const std::string& text, nhms::FitOptions& fit) {
  const auto comma = text.find(',');
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    std::size_t used = 0;
    fit.lower_factor = std::stod(text.substr(0, comma), &used);
    if (used != comma) throw std::invalid_argument("lower");
    fit.upper_factor = std::stod(text.substr(comma + 1), &used);
    if (used != text.size() - comma - 1) throw std::invalid_argument("upper");
  } catch (const std::exception&) {
    throw nhms::InputError("--bounds must be LOWER,UPPER factors of the start, e.g. 0.2,5 (got '" +
                           text + "')");
  }
}

nhms::PlantOverrides Values(const std::vector<nhms::FittedParameter>& fitted) {
  nhms::PlantOverrides values;
  for (const auto& p : fitted)
    values.push_back({p.name, nhms::ParameterOverride::Kind::kValue, p.value});
  return values;
}

void WriteFile(const std::string& path, const std::string& text) {
  nhms::OutputFile out(path);
  std::fputs(text.c_str(), out.stream());
  out.Commit();
}

// scripts/plot_identification.py over the signals CSV; the python found at configure time.
void Plot(const std::string& csv, const std::string& dir) {
  const std::string python = NHMS_PLOT_PYTHON;
  if (python.empty()) {
    std::fprintf(stderr, "nhms-identify: no plots: the build found no python3 with matplotlib\n");
    return;
  }
  std::vector<std::string> args = {python, nhms::ProjectFile("scripts/plot_identification.py"), csv,
                                   dir};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw nhms::RuntimeFault("cannot start " + python + " for the plots");
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw nhms::RuntimeFault(args[1] + " failed on " + csv);
  }
}

int Run(const Options& options) {
  nhms::FitOptions fit;
  fit.names = SplitComma(options.fit);
  ParseBounds(options.bounds, fit);
  for (int s = 0; s < 3; ++s) fit.use_signal[s] = false;
  for (const std::string& name : SplitComma(options.signals)) {
    bool known = false;
    for (int s = 0; s < 3; ++s) {
      if (name == nhms::kFittedSignals[s]) fit.use_signal[s] = known = true;
    }
    if (!known) throw nhms::InputError("--signals: '" + name + "' is none of y, p_a, p_b");
  }
  fit.max_iterations = options.max_iterations;
  std::vector<nhms::NamedPath> inputs = {{"RECORD", options.record_path},
                                         {"--model", options.model_path}};
  if (!options.validation_path.empty()) inputs.push_back({"--validate", options.validation_path});
  if (!options.output_path.empty()) nhms::CheckOutputPath({"-o", options.output_path}, inputs);
  if (!options.report_dir.empty()) {
    std::filesystem::create_directories(options.report_dir);
  }
  const nhms::Record record = nhms::ReadRecord(options.record_path);
  std::optional<nhms::Record> validation;
  if (!options.validation_path.empty()) validation = nhms::ReadRecord(options.validation_path);
  std::fprintf(stderr, "nhms-identify: %zu samples of %s (%.3g s), fitting %s\n", record.size(),
               record.source.c_str(), record.size() * record.period_s, options.fit.c_str());
  fit.on_iteration = [&](int iteration, double cost, const std::vector<double>& values) {
    std::fprintf(stderr, "  iteration %2d  cost %.6g ", iteration, cost);
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::fprintf(stderr, " %s %.6g", fit.names[i].c_str(), values[i]);
    }
    std::fprintf(stderr, "\n");
  };
  nhms::IdentificationReport report;
  report.start_model = options.model_path;
  report.record = options.record_path;
  report.signals = options.signals;
  report.fit = nhms::FitModel(options.model_path, record, fit);
  const nhms::PlantOverrides fitted = Values(report.fit.parameters);
  std::optional<nhms::Replay> validation_start, validation_fit;
  if (validation) {
    validation_start = nhms::ReplayRecord(options.model_path, {}, *validation);
    validation_fit = nhms::ReplayRecord(options.model_path, fitted, *validation);
    report.validation =
        nhms::Validation{validation->source, nhms::Nrmse(*validation, *validation_start),
                         nhms::Nrmse(*validation, *validation_fit)};
  }
  if (!options.output_path.empty()) {
    WriteFile(options.output_path, nhms::WriteFittedModel(options.model_path, report.fit.parameters,
                                                          options.record_path));
  }
  const std::string markdown = nhms::FormatReportMarkdown(report);
  if (!options.report_dir.empty()) {
    const std::filesystem::path dir(options.report_dir);
    WriteFile((dir / "report.md").string(), markdown);
    WriteFile((dir / "report.json").string(), nhms::ReportJson(report).dump(2) + "\n");
    const std::string csv = (dir / "signals.csv").string();
    {
      std::ofstream out(csv);
      nhms::WriteSignalsCsvHeader(out);
      nhms::WriteSignalsCsv("fit", record, nhms::ReplayRecord(options.model_path, {}, record),
                            nhms::ReplayRecord(options.model_path, fitted, record), out);
      if (validation) {
        nhms::WriteSignalsCsv("validation", *validation, *validation_start, *validation_fit, out);
      }
      if (!(out.close(), out)) throw nhms::InputError(csv + ": cannot write");
    }
    Plot(csv, options.report_dir);
  }
  if (options.json) {
    std::cout << nhms::ReportJson(report).dump() << "\n";
  } else {
    std::cout << markdown;
  }
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-identify", [&] {
    Options options;
    CLI::App app{"nhms-identify: model parameters fitted to a recorded experiment"};
    app.add_option(
           "RECORD", options.record_path,
           "an LCM log of a run (nhms-run --log, a rig's), or a CSV t,u,y,p_a,p_b (s, V, m, "
           "Pa, Pa)")
        ->required();
    app.add_option("--model", options.model_path, "the start model (MJCF, e.g. from nhms-model)")
        ->required();
    app.add_option("--fit", options.fit,
                   "the parameters to fit, comma-separated: custom numerics of the model "
                   "(flow_gain, bulk_modulus, f_coulomb, ...) and mass, stiffness, damping")
        ->required();
    app.add_option("--validate", options.validation_path,
                   "a second record (log or CSV) to judge the fitted model on");
    app.add_option("-o,--output", options.output_path, "write the fitted model (MJCF) here");
    app.add_option("--report", options.report_dir,
                   "write report.md, report.json, signals.csv and the plots into this folder");
    app.add_option("--bounds", options.bounds,
                   "LOWER,UPPER: each parameter kept within these factors of its start")
        ->capture_default_str();
    app.add_option("--signals", options.signals,
                   "the measured signals to fit to: y alone for a rig without pressure transducers")
        ->capture_default_str();
    app.add_option("--max-iterations", options.max_iterations, "Levenberg-Marquardt iterations")
        ->capture_default_str();
    app.add_flag("--json", options.json, "print the report as JSON on stdout");
    nhms::ParseCommandLine(app, argc, argv);
    nhms::RequireFlagValue("--max-iterations", options.max_iterations, options.max_iterations >= 1,
                           ">= 1");
    return Run(options);
  });
}

// nhms-sim: the plant process (INTERFACES.md). Loads the MJCF and steps MuJoCo with the plugins;
// either open loop from a voltage schedule (--open-loop, no LCM), or as the plant end of the LCM
// loop (--mode lockstep|realtime).

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.h"
#include "core/program.h"
#include "experiment/open_loop_experiment.h"
#include "experiment/voltage_schedule.h"
#include "plant/plant.h"

namespace {

struct SimOptions {
  std::string model;  // empty: DefaultModel()
  std::string lcm_url;
  std::string channel_prefix = "NHMS_";
  std::string mode = "realtime";
  double rate_hz = 200;
  double duration_s = 0;
  double realtime_factor = 1;
  std::string open_loop_csv;
  std::string output_csv;
};

void RequireNumber(const char* flag, double value, bool ok, const char* rule) {
  if (!std::isfinite(value) || !ok) {
    char text[128];
    std::snprintf(text, sizeof text, "%s must be %s (got %g)", flag, rule, value);
    throw nhms::InputError(text);
  }
}

// models/nhms.xml below the working directory, else the source tree's.
std::string DefaultModel() {
  const std::string relative = "models/nhms.xml";
  if (std::filesystem::exists(relative)) return relative;
  return std::string(NHMS_SOURCE_DIR) + "/" + relative;
}

int RunOpenLoop(const SimOptions& options) {
  const auto plant = nhms::Plant::FromFile(options.model);
  const auto schedule = nhms::VoltageSchedule::FromFile(options.open_loop_csv);
  std::ofstream out(options.output_csv);
  if (!out) throw nhms::InputError(options.output_csv + ": cannot write the output");
  nhms::RunOpenLoopExperiment(*plant, schedule, {options.rate_hz, options.duration_s}, out);
  out.close();
  if (!out) throw nhms::RuntimeFault(options.output_csv + ": writing the output failed");
  return nhms::kExitOk;
}

int RunLcm(const SimOptions&) {
  throw nhms::InputError("--mode needs the LCM transport (not built yet)");
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-sim", [&] {
    SimOptions options;
    CLI::App app{"nhms-sim: the hydraulic plant, stepped by MuJoCo with the valve, chamber and "
                 "LuGre plugins"};
    app.add_option("--model", options.model, "MJCF model (default models/nhms.xml)");
    auto* lcm_url = app.add_option("--lcm-url", options.lcm_url, "LCM provider URL");
    auto* prefix = app.add_option("--channel-prefix", options.channel_prefix, "LCM channel prefix")
                       ->capture_default_str();
    auto* mode = app.add_option("--mode", options.mode, "lockstep or realtime")
                     ->check(CLI::IsMember({"lockstep", "realtime"}))
                     ->capture_default_str();
    app.add_option("--rate", options.rate_hz, "control rate, Hz")->capture_default_str();
    app.add_option("--duration", options.duration_s, "simulated time, s (0 = until stopped)")
        ->capture_default_str();
    auto* factor = app.add_option("--realtime-factor", options.realtime_factor,
                                  "realtime mode: simulated s per wall-clock s")
                       ->capture_default_str();
    auto* open_loop = app.add_option("--open-loop", options.open_loop_csv,
                                     "open-loop experiment, no LCM: voltage schedule CSV 't,u'");
    auto* output = app.add_option("--output", options.output_csv,
                                  "open-loop experiment: output CSV, one row per control period");
    open_loop->needs(output);
    output->needs(open_loop);
    for (CLI::Option* lcm_only : {lcm_url, prefix, mode, factor}) open_loop->excludes(lcm_only);
    nhms::ParseCommandLine(app, argc, argv);
    RequireNumber("--rate", options.rate_hz, options.rate_hz > 0, "> 0");
    RequireNumber("--duration", options.duration_s, options.duration_s >= 0, ">= 0");
    RequireNumber("--realtime-factor", options.realtime_factor, options.realtime_factor > 0, "> 0");

    if (options.model.empty()) options.model = DefaultModel();
    return options.open_loop_csv.empty() ? RunLcm(options) : RunOpenLoop(options);
  });
}

// nhms-inner-loop: the pressure loop linearised about operating points of the paper run, sampled
// at the control period with the hold, with the PID as implemented and with casc-ff's
// feedforward (README "Inner-loop analysis"). Prints Markdown tables: the operating points, the
// margins on the nominal plant and the pressure-loop cases of the robustness sweep, and with
// --retune the PID gains that keep a margin on all of them; --bode-csv writes the frequency
// responses on the nominal plant (scripts/inner_loop_analysis.py plots them).

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "nhms/analysis/discrete_pid_model.h"
#include "nhms/analysis/loop_margins.h"
#include "nhms/analysis/paper_operating_points.h"
#include "nhms/analysis/pressure_loop_model.h"
#include "nhms/analysis/pressure_plant_linearisation.h"
#include "nhms/analysis/step_figures.h"
#include "nhms/analysis/valve_inverse_feedforward.h"
#include "nhms/control/controller_config.h"
#include "nhms/core/errors.h"
#include "nhms/core/output_file.h"
#include "nhms/core/program.h"
#include "nhms/core/project_files.h"
#include "nhms/plant/plant.h"

namespace {

constexpr double kOmegaMin = 1.0;  // rad/s, the low end of the margins' search and the plot
constexpr double kSineOmega = 2 * M_PI * 5;  // rad/s, the paper's 5 Hz sine
constexpr double kStepPa = 1e4;              // the linear step response's size (linear: any)
constexpr int kStepSamples = 40;

struct Options {
  std::string model_path;
  std::string config_path;
  std::string bode_csv;
  bool retune = false;
};

struct PlantCase {
  const char* name;
  nhms::PlantOverrides overrides;
};

nhms::ParameterOverride Factor(const char* name, double factor) {
  return {name, nhms::ParameterOverride::Kind::kFactor, factor};
}

// The cases of config/sweeps/robustness.yaml that move the pressure loop, and the two corners
// its comments (config/controllers.yaml) report unstable with casc-lugre.
std::vector<PlantCase> Cases() {
  return {{"nominal", {}},
          {"beta x0.5", {Factor("bulk_modulus", 0.5)}},
          {"beta x1.5", {Factor("bulk_modulus", 1.5)}},
          {"K_v x1.4", {Factor("flow_gain", 1.4)}},
          {"spool omega x0.5", {Factor("spool_omega", 0.5)}},
          {"beta x1.5, K_v x1.4", {Factor("bulk_modulus", 1.5), Factor("flow_gain", 1.4)}},
          {"beta x0.5, spool x0.5", {Factor("bulk_modulus", 0.5), Factor("spool_omega", 0.5)}}};
}

// One operating point of one plant, linearised: the loop with the PID, and with casc-ff.
struct PointLoops {
  nhms::PressureOperatingPoint point;
  double jacobian_error;
  nhms::PressureLoopModel pid;
  nhms::PressureLoopModel ff;
};

std::vector<PointLoops> LoopsOf(const PlantCase& c, const Options& options,
                                const nhms::ControllerConfig& config,
                                const std::vector<nhms::PaperSample>& samples, double pid_scale_p,
                                double pid_scale_i) {
  const auto plant = nhms::Plant::FromFile(options.model_path, c.overrides);
  const nhms::ValveInverseFeedforward feedforward(config);
  nhms::PressurePidGains gains = config.pressure_pid;
  gains.kp *= pid_scale_p;
  gains.ki *= pid_scale_i;
  const nhms::DiscretePidModel pid = nhms::DiscretePidModel::Of(gains, config.period);
  std::vector<PointLoops> loops;
  for (const auto& point : nhms::TrimAll(plant->parameters(), samples)) {
    const nhms::LinearPressurePlant linear = nhms::LinearisePressurePlant(*plant, point);
    loops.push_back({point, linear.relative_error,
                     nhms::PressureLoopModel(linear, config.period, pid),
                     nhms::PressureLoopModel(linear, config.period, pid,
                                             feedforward.LinearAbout(point.v, point.p_l))});
  }
  return loops;
}

nhms::LoopMargins Margins(const nhms::PressureLoopModel& loop) {
  return nhms::MarginsOf([&](double w) { return loop.OpenLoop(w); }, kOmegaMin, loop.nyquist());
}

std::string Fixed(double x, int decimals) {
  if (std::isnan(x)) return "-";
  if (std::isinf(x)) return "inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return buffer;
}

// Lag of p_L behind p_Ld at the paper's sine, in control periods.
double LagSamples(const nhms::PressureLoopModel& loop) {
  return -std::arg(loop.ClosedLoop(kSineOmega)) / (kSineOmega * loop.period());
}

void PrintPoints(const std::vector<nhms::PaperSample>& samples,
                 const std::vector<PointLoops>& nominal, double u_max) {
  std::printf(
      "| point | t [s] | y [mm] | v [m/s] | p_L [bar] | x_v (steady) | u [V] | Jacobian rel. error "
      "|\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    const auto& p = nominal[i].point;
    std::printf("| %s | %s | %s | %s | %s | %s%s | %s | %.1e |\n", p.name.c_str(),
                Fixed(samples[i].t, 3).c_str(), Fixed(p.y * 1e3, 2).c_str(), Fixed(p.v, 3).c_str(),
                Fixed(p.p_l / 1e5, 2).c_str(), Fixed(p.x_v, 4).c_str(),
                p.steady ? "" : " (overlap edge)", Fixed(p.x_v * u_max, 3).c_str(),
                nominal[i].jacobian_error);
  }
  std::printf("\n");
}

void PrintMargins(const std::vector<PlantCase>& cases,
                  const std::vector<std::vector<PointLoops>>& all) {
  std::printf(
      "| plant | point | w_c [rad/s] | PM [deg] | w_180 [rad/s] | GM [x] | max\\|pole\\| | rise "
      "[ms] | overshoot [%%] | lag at 5 Hz [samples] | casc-ff PM [deg] | casc-ff GM [x] | casc-ff "
      "lag at 5 Hz [samples] |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t c = 0; c < cases.size(); ++c) {
    for (const PointLoops& l : all[c]) {
      const nhms::LoopMargins pid = Margins(l.pid), ff = Margins(l.ff);
      const nhms::StepFigures step =
          nhms::StepFiguresOf(l.pid.StepResponse(kStepPa, kStepSamples), kStepPa, l.pid.period());
      std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                  cases[c].name, l.point.name.c_str(), Fixed(pid.gain_crossover, 0).c_str(),
                  Fixed(pid.phase_margin_deg, 1).c_str(), Fixed(pid.phase_crossover, 0).c_str(),
                  Fixed(pid.gain_margin, 2).c_str(), Fixed(l.pid.SpectralRadius(), 3).c_str(),
                  Fixed(step.rise_time_s * 1e3, 1).c_str(), Fixed(step.overshoot * 100, 0).c_str(),
                  Fixed(LagSamples(l.pid), 2).c_str(), Fixed(ff.phase_margin_deg, 1).c_str(),
                  Fixed(ff.gain_margin, 2).c_str(), Fixed(LagSamples(l.ff), 2).c_str());
    }
  }
  std::printf("\n");
}

void WriteBode(const std::string& path, const std::vector<PointLoops>& nominal) {
  std::ostringstream out;
  out << "point,loop,omega,open_re,open_im,closed_re,closed_im\n";
  out.precision(10);
  for (const PointLoops& l : nominal) {
    for (const auto& [name, loop] : {std::pair{"PID", &l.pid}, std::pair{"casc-ff", &l.ff}}) {
      constexpr int kPoints = 400;
      for (int i = 0; i < kPoints; ++i) {
        const double w = kOmegaMin * std::pow(loop->nyquist() / kOmegaMin, i / (kPoints - 1.0));
        const auto open = loop->OpenLoop(w), closed = loop->ClosedLoop(w);
        out << l.point.name << ',' << name << ',' << w << ',' << open.real() << ',' << open.imag()
            << ',' << closed.real() << ',' << closed.imag() << '\n';
      }
    }
  }
  nhms::OutputFile file(path);
  std::fputs(out.str().c_str(), file.stream());
  file.Commit();
}

// K_P and K_I scaled on a grid: the scaling whose worst margins over every case and point are
// largest (GM in dB against PM / 5 deg, equal weight: 6 dB and 30 deg count alike).
void Retune(const Options& options, const nhms::ControllerConfig& config,
            const std::vector<PlantCase>& cases, const std::vector<nhms::PaperSample>& samples) {
  std::printf(
      "| K_P [V/Pa] | K_I [V/(Pa s)] | worst PM [deg] | worst GM [x] | nominal w_c at peak "
      "velocity [rad/s] |\n");
  std::printf("|---:|---:|---:|---:|---:|\n");
  const double p_scales[] = {0.4, 0.5, 0.6, 0.7, 0.8, 1.0};
  const double i_scales[] = {0.25, 0.5, 1.0};
  double best_score = -1e300;
  std::string best_row;
  for (double sp : p_scales) {
    for (double si : i_scales) {
      double worst_pm = 1e300, worst_gm = 1e300, nominal_crossover = 0;
      for (const PlantCase& c : cases) {
        for (const PointLoops& l : LoopsOf(c, options, config, samples, sp, si)) {
          const nhms::LoopMargins m = Margins(l.pid);
          worst_pm = std::min(worst_pm, std::isnan(m.phase_margin_deg) ? -180 : m.phase_margin_deg);
          worst_gm = std::min(worst_gm, m.gain_margin);
          if (&c == &cases[0] && l.point.name == "peak velocity")
            nominal_crossover = m.gain_crossover;
        }
      }
      char row[256];
      std::snprintf(row, sizeof row, "| %.3g | %.3g | %s | %s | %s |\n",
                    sp * config.pressure_pid.kp, si * config.pressure_pid.ki,
                    Fixed(worst_pm, 1).c_str(), Fixed(worst_gm, 2).c_str(),
                    Fixed(nominal_crossover, 0).c_str());
      std::printf("%s", row);
      const double score = std::min(20 * std::log10(worst_gm) / 6, worst_pm / 30);
      if (score > best_score) {
        best_score = score;
        best_row = row;
      }
    }
  }
  std::printf("\nbest worst-case margins:\n\n%s", best_row.c_str());
}

int Work(const Options& options) {
  if (!options.bode_csv.empty()) {
    nhms::CheckOutputPath({"--bode-csv", options.bode_csv},
                          {{"--model", options.model_path}, {"--config", options.config_path}});
  }
  const nhms::ControllerConfig config = nhms::LoadControllerConfig(options.config_path);
  const auto nominal_plant = nhms::Plant::FromFile(options.model_path);
  nhms::CheckValveRange(config, nominal_plant->parameters().u_max, options.model_path);
  const std::vector<nhms::PaperSample> samples =
      nhms::PaperOperatingSamples(*nominal_plant, config);
  const std::vector<PlantCase> cases = Cases();
  std::vector<std::vector<PointLoops>> all;
  for (const PlantCase& c : cases) all.push_back(LoopsOf(c, options, config, samples, 1, 1));
  PrintPoints(samples, all[0], config.hydraulics.u_max);
  PrintMargins(cases, all);
  if (!options.bode_csv.empty()) WriteBode(options.bode_csv, all[0]);
  if (options.retune) Retune(options, config, cases, samples);
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-inner-loop", [&] {
    Options options;
    options.model_path = nhms::ProjectFile("models/nhms.xml");
    CLI::App app{
        "The pressure loop linearised about the paper run's operating points: margins, "
        "step figures, frequency responses (PID and casc-ff)"};
    app.add_option("--model", options.model_path, "MJCF model")->capture_default_str();
    app.add_option("--config", options.config_path,
                   "controller YAML (default config/controllers.yaml)");
    app.add_option("--bode-csv", options.bode_csv,
                   "write the nominal plant's frequency responses here");
    app.add_flag("--retune", options.retune, "also search K_P, K_I for margins on every case");
    nhms::ParseCommandLine(app, argc, argv);
    if (options.config_path.empty()) options.config_path = nhms::DefaultControllerConfigPath();
    return Work(options);
  });
}

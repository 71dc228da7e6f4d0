// nhms-excite: an input signal for identification (docs/identification.md, "The experiment"):
// multisine, PRBS, chirp or random steps, written as the voltage schedule nhms-sim --open-loop
// and nhms-run --excite read.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/excitation/chirp.h"
#include "nhms/excitation/excitation_signal.h"
#include "nhms/excitation/multisine.h"
#include "nhms/excitation/prbs.h"
#include "nhms/excitation/random_steps.h"

namespace {

// "0.2-20" -> {0.2, 20}.
void ParseBand(const std::string& text, double& low, double& high) {
  const auto dash = text.find('-', 1);
  std::size_t used_low = 0, used_high = 0;
  try {
    if (dash == std::string::npos) throw std::invalid_argument("no dash");
    low = std::stod(text.substr(0, dash), &used_low);
    high = std::stod(text.substr(dash + 1), &used_high);
  } catch (const std::exception&) {
    throw nhms::InputError("--band must be F1-F2 in Hz, e.g. 0.2-20 (got '" + text + "')");
  }
  if (used_low != dash || used_high != text.size() - dash - 1 || !(low >= 0 && low < high)) {
    throw nhms::InputError("--band must be F1-F2 in Hz with 0 <= F1 < F2 (got '" + text + "')");
  }
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-excite", [&] {
    std::string kind;
    std::string output;
    std::string band = "0.2-20";
    std::string column = "u";
    double duration = 0, amplitude = 0, rate = 200, crest = 1.6, clock = 0.02, hold = 1;
    int order = 10;
    unsigned seed = 1;
    bool logarithmic = false;
    CLI::App app{"nhms-excite: an excitation for identification, as a voltage schedule (t,u)"};
    app.add_option("KIND", kind, "multisine | prbs | chirp | steps")
        ->required()
        ->check(CLI::IsMember({"multisine", "prbs", "chirp", "steps"}));
    app.add_option("--duration", duration, "s, the record's length")->required();
    app.add_option("--amplitude", amplitude, "V, the peak voltage")->required();
    app.add_option("--rate", rate, "samples per second (each held until the next)")
        ->capture_default_str();
    app.add_option("--band", band, "multisine, chirp: F1-F2 in Hz")->capture_default_str();
    app.add_option("--crest-factor", crest, "multisine: the crest factor to reach (peak / rms)")
        ->capture_default_str();
    app.add_option("--clock", clock, "prbs: s per bit")->capture_default_str();
    app.add_option("--order", order, "prbs: register bits (period 2^order - 1 bits)")
        ->capture_default_str();
    app.add_flag("--log", logarithmic, "chirp: sweep logarithmically in frequency");
    app.add_option("--hold", hold, "steps: s per level")->capture_default_str();
    app.add_option("--seed", seed, "prbs, steps: the generator's seed")->capture_default_str();
    app.add_option("--column", column, "the voltage column's name: u, or a cylinder's name")
        ->capture_default_str();
    app.add_option("-o,--output", output, "the schedule CSV; default: stdout");
    nhms::ParseCommandLine(app, argc, argv);
    nhms::RequireFlagValue("--duration", duration, duration > 0, "> 0");
    nhms::RequireFlagValue("--amplitude", amplitude, amplitude > 0, "> 0");
    nhms::RequireFlagValue("--rate", rate, rate > 0, "> 0");

    nhms::ExcitationSignal signal;
    std::string about;
    if (kind == "multisine") {
      nhms::MultisineOptions o;
      o.duration_s = duration;
      o.rate_hz = rate;
      o.amplitude_v = amplitude;
      o.crest_factor = crest;
      ParseBand(band, o.f_low_hz, o.f_high_hz);
      const nhms::Multisine m = nhms::MakeMultisine(o);
      signal = m.signal;
      about = std::to_string(m.frequencies_hz.size()) + " lines " +
              std::to_string(m.frequencies_hz.front()) + " .. " +
              std::to_string(m.frequencies_hz.back()) + " Hz";
    } else if (kind == "prbs") {
      nhms::PrbsOptions o;
      o.duration_s = duration;
      o.rate_hz = rate;
      o.amplitude_v = amplitude;
      o.clock_s = clock;
      o.order = order;
      o.seed = seed;
      signal = nhms::MakePrbs(o);
      about = "order " + std::to_string(order);
    } else if (kind == "chirp") {
      nhms::ChirpOptions o;
      o.duration_s = duration;
      o.rate_hz = rate;
      o.amplitude_v = amplitude;
      o.logarithmic = logarithmic;
      ParseBand(band, o.f_low_hz, o.f_high_hz);
      signal = nhms::MakeChirp(o);
      about = logarithmic ? "logarithmic" : "linear";
    } else {
      nhms::StepsOptions o;
      o.duration_s = duration;
      o.rate_hz = rate;
      o.amplitude_v = amplitude;
      o.hold_s = hold;
      o.seed = seed;
      signal = nhms::MakeRandomSteps(o);
      about = "hold " + std::to_string(hold) + " s";
    }
    if (output.empty()) {
      nhms::WriteExcitationCsv(signal, column, std::cout);
    } else {
      std::ofstream out(output);
      nhms::WriteExcitationCsv(signal, column, out);
      if (!(out.close(), out)) throw nhms::InputError("-o " + output + ": cannot write");
    }
    std::fprintf(stderr, "nhms-excite: %s, %zu samples at %g Hz, %s, crest factor %.3f\n",
                 kind.c_str(), signal.u.size(), rate, about.c_str(), nhms::CrestFactor(signal.u));
    return nhms::kExitOk;
  });
}

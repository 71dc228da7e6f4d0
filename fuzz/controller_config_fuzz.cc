// ParseControllerConfig (nhms-ctrl / nhms-run --config) on arbitrary text: either a config
// whose values are finite and inside the ranges the reader promises, from which every
// controller's node can be built, or one InputError line naming the file. Any other exception
// (yaml-cpp's included) is a crash.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/core/errors.h"
#include "nhms/nodes/control_node.h"

#include "fuzz_check.h"

constexpr double kPi = 3.14159265358979323846;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "controllers.yaml";
  nhms::ControllerConfig c;
  try {
    c = nhms::ParseControllerConfig(std::string(reinterpret_cast<const char*>(data), size), source);
  } catch (const nhms::InputError& e) {
    nhms::fuzz::CheckOneLineNaming(e.what(), source);
    return 0;
  }
  NHMS_FUZZ_CHECK(c.period > 0 && c.period <= 1, "control_period");
  NHMS_FUZZ_CHECK(c.bessel_cutoff > 0 && c.bessel_cutoff <= kPi / c.period, "bessel_cutoff");
  const double u_max = c.hydraulics.u_max;
  NHMS_FUZZ_CHECK(std::isfinite(u_max) && u_max > 0, "u_max");
  NHMS_FUZZ_CHECK(
      (c.pressure_pid.u_max == u_max || c.sections.count("casc") == 0) && c.pi.u_max == u_max,
      "u_max copies");
  NHMS_FUZZ_CHECK(std::isfinite(c.pressure_pid.velocity_feedforward), "k_v");
  // A config the reader accepted that has every controller's section builds every controller,
  // Bessel filter included, with no exception at all; one that lacks a section a controller is
  // built from (casc-ff also reads casc's) refuses that controller in one line naming the file.
  bool every_section = true;
  for (const std::string& section : nhms::ControllerConfigSections()) {
    every_section = every_section && c.sections.count(section) > 0;
  }
  for (const std::string& name : nhms::ControllerNames()) {
    if (every_section) {
      nhms::MakeControlNode(name, "paper", c);
      continue;
    }
    try {
      nhms::MakeControlNode(name, "paper", c);
    } catch (const nhms::InputError& e) {
      nhms::fuzz::CheckOneLineNaming(e.what(), source);
    }
  }
  return 0;
}

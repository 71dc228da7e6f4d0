#include "nhms/control/controller_registry.h"

#include <algorithm>
#include <deque>
#include <mutex>

#include "nhms/control/cascade_controller.h"
#include "nhms/control/feedforward_cascade_controller.h"
#include "nhms/control/full_backstepping_controller.h"
#include "nhms/control/pi_position_controller.h"
#include "nhms/core/errors.h"

namespace nhms {
namespace {

// casc's gain estimator and normalisation around `pid` (the cascades' own PIDs differ).
AdaptivePressureLoop AdaptivePressureLoopOf(const ControllerConfig& config,
                                            const PressurePid& pid) {
  return AdaptivePressureLoop(
      pid,
      PressureLoopGainEstimator(config.pressure_gain_estimator, config.hydraulics, config.spool,
                                config.period),
      LoadPressureObserver(config.backstepping.rest_hold.pressure_observer_rate, config.period),
      config.pid_normalisation, config.estimate_bounds.adaptation_stroke);
}

std::unique_ptr<Controller> MakeCascade(const std::string& name,
                                        BacksteppingController::Friction friction,
                                        const ControllerConfig& config) {
  return std::make_unique<CascadeController>(
      name,
      BacksteppingController(config.DesignModel(), config.backstepping, config.estimate_bounds,
                             friction, config.period),
      AdaptivePressureLoopOf(config, PressurePid(config.pressure_pid, config.period)));
}

std::vector<ControllerSpec> BuiltIn() {
  std::vector<ControllerSpec> specs;
  specs.push_back({"casc-lugre",
                   "casc",
                   true,
                   [](const ControllerConfig& c) {
                     return MakeCascade("casc-lugre", BacksteppingController::Friction::kLuGre, c);
                   },
                   {},
                   "tab:red"});
  specs.push_back({"casc",
                   "casc",
                   true,
                   [](const ControllerConfig& c) {
                     return MakeCascade("casc", BacksteppingController::Friction::kViscousOnly, c);
                   },
                   {},
                   "tab:blue"});
  specs.push_back({"pi",
                   "pi",
                   false,
                   [](const ControllerConfig& c) {
                     return std::make_unique<PiPositionController>(c.pi, c.period);
                   },
                   {},
                   "tab:green"});
  specs.push_back({"bs2", "bs2", false,
                   [](const ControllerConfig& c) {
                     return std::make_unique<FullBacksteppingController>(c.bs2);
                   },
                   [](const ControllerConfig& c) { return c.bs2.period; }, "tab:purple"});
  // casc-lugre's outer loop with its own error gains and the model-based pressure feed-forward;
  // it adapts as casc does, so it needs the casc section too.
  specs.push_back({"casc-ff",
                   "casc_ff",
                   true,
                   [](const ControllerConfig& c) -> std::unique_ptr<Controller> {
                     c.RequireSection("casc", "casc-ff");
                     const FeedforwardCascadeSettings& ff = c.casc_ff;
                     return std::make_unique<FeedforwardCascadeController>(
                         "casc-ff",
                         BacksteppingController(c.DesignModel(), ff.backstepping, c.estimate_bounds,
                                                BacksteppingController::Friction::kLuGre, c.period),
                         AdaptivePressureLoopOf(c, PressurePid(ff.pid, c.period)),
                         ValveFlowInverse(c.hydraulics), ff.feedforward_lead,
                         LoadMassEstimator(ff.mass_estimator, c.DesignModel(), c.period));
                   },
                   {},
                   "tab:orange"});
  return specs;
}

// Registration happens at start-up, lookups from every thread of a sweep: one lock for both. A
// deque, so that the references FindController hands out stay valid as controllers are added.
struct Registry {
  std::mutex mutex;
  std::deque<ControllerSpec> specs;
  Registry() {
    for (ControllerSpec& spec : BuiltIn()) specs.push_back(std::move(spec));
  }
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

}  // namespace

void RegisterController(ControllerSpec spec) {
  if (spec.name.empty() || !spec.make) {
    throw InputError("RegisterController: a controller needs a name and a make function ('" +
                     spec.name + "')");
  }
  Registry& registry = TheRegistry();
  const std::lock_guard<std::mutex> lock(registry.mutex);
  for (const ControllerSpec& s : registry.specs) {
    if (s.name == spec.name) {
      throw InputError("RegisterController: controller '" + spec.name + "' exists already");
    }
  }
  registry.specs.push_back(std::move(spec));
}

std::string ControllerColour(const std::string& name) {
  // The seed's: red with friction compensation, blue without; then colours no built-in uses.
  static const char* const kPalette[] = {"tab:brown", "tab:pink", "tab:olive", "tab:cyan",
                                         "tab:gray"};
  const ControllerSpec& spec = FindController(name);
  if (!spec.colour.empty()) return spec.colour;
  Registry& registry = TheRegistry();
  const std::lock_guard<std::mutex> lock(registry.mutex);
  std::size_t uncoloured = 0;
  for (const ControllerSpec& s : registry.specs) {
    if (s.name == name) break;
    if (s.colour.empty()) ++uncoloured;
  }
  return kPalette[uncoloured % std::size(kPalette)];
}

std::vector<std::string> ControllerNames() {
  Registry& registry = TheRegistry();
  const std::lock_guard<std::mutex> lock(registry.mutex);
  std::vector<std::string> names;
  for (const ControllerSpec& s : registry.specs) names.push_back(s.name);
  return names;
}

const ControllerSpec& FindController(const std::string& name) {
  Registry& registry = TheRegistry();
  {
    const std::lock_guard<std::mutex> lock(registry.mutex);
    for (const ControllerSpec& s : registry.specs) {
      if (s.name == name) return s;
    }
  }
  throw InputError("unknown controller '" + name + "' (valid: " + JoinedControllerNames(", ") +
                   ")");
}

std::string JoinedControllerNames(const std::string& separator) {
  std::string joined;
  for (const std::string& n : ControllerNames()) joined += (joined.empty() ? "" : separator) + n;
  return joined;
}

void RequireControllerName(const std::string& name) { FindController(name); }

std::unique_ptr<Controller> MakeController(const std::string& name,
                                           const ControllerConfig& config) {
  const ControllerSpec& spec = FindController(name);
  if (!spec.config_section.empty()) config.RequireSection(spec.config_section, name);
  return spec.make(config);
}

std::vector<std::string> ControllerConfigSections() {
  std::vector<std::string> sections;
  for (const std::string& name : ControllerNames()) {
    const std::string& section = FindController(name).config_section;
    if (!section.empty() &&
        std::find(sections.begin(), sections.end(), section) == sections.end()) {
      sections.push_back(section);
    }
  }
  return sections;
}

}  // namespace nhms

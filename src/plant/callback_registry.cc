#include "plant/callback_registry.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace nhms {
namespace {

// One model's routing table: the owning plugin of each actuator id (or null), and the plugins
// whose forces act on dof load_dof.
struct Routes {
  std::vector<const ActuatorPlugin*> by_actuator;
  std::vector<const ActuatorPlugin*> forces;
  int load_dof = 0;
};

struct RegistryState {
  std::mutex mutex;
  std::unordered_map<const mjModel*, std::unique_ptr<const Routes>> routes;  // under mutex
};

RegistryState& State() {
  static RegistryState state;
  return state;
}

// Changed only under the registry's mutex, read on every callback: at namespace scope it is
// constant-initialised, so reading it needs no static-initialisation guard.
std::atomic<std::uint64_t> routing_generation{1};

// The thread's last lookup: one model's routing table (null when nobody registered the model),
// its actuator routes as a plain array (m->nu entries), valid while routing_generation has not
// changed.
struct LookupCache {
  const mjModel* model = nullptr;
  const Routes* routes = nullptr;
  const ActuatorPlugin* const* by_actuator = nullptr;
  int size = 0;
  std::uint64_t generation = 0;  // 0: never valid
};
thread_local LookupCache last_lookup;

// The slow path, once per thread and model or after a registration changed.
[[gnu::noinline]] void Refresh(const mjModel* m) {
  RegistryState& state = State();
  std::lock_guard<std::mutex> lock(state.mutex);
  const auto found = state.routes.find(m);
  const Routes* routes = found == state.routes.end() ? nullptr : found->second.get();
  last_lookup.model = m;
  last_lookup.routes = routes;
  last_lookup.by_actuator = routes == nullptr ? nullptr : routes->by_actuator.data();
  last_lookup.size = routes == nullptr ? 0 : static_cast<int>(routes->by_actuator.size());
  last_lookup.generation = routing_generation.load(std::memory_order_relaxed);
}

// On the hot path (RK4 asks at four stages of every step): a hit is two compares and one atomic
// load.
inline const LookupCache& Lookup(const mjModel* m) {
  if (last_lookup.model != m ||
      last_lookup.generation != routing_generation.load(std::memory_order_acquire)) {
    Refresh(m);
  }
  return last_lookup;
}

inline const ActuatorPlugin* Owner(const mjModel* m, int actuator) {
  Lookup(m);
  if (static_cast<unsigned>(actuator) >= static_cast<unsigned>(last_lookup.size)) return nullptr;
  return last_lookup.by_actuator[actuator];
}

// MuJoCo reads the callback pointers without synchronisation, so they are written once, during
// static initialisation while the process has one thread, never while a model may be stepping.
// A function someone else installed first is left alone; Register then refuses to run.
const bool kCallbacksInstalled = [] {
  if (mjcb_act_dyn == nullptr) mjcb_act_dyn = &CallbackRegistry::ActivationRate;
  if (mjcb_passive == nullptr) mjcb_passive = &CallbackRegistry::PassiveForce;
  return true;
}();

void RequireOurCallbacks() {
  if (mjcb_act_dyn != &CallbackRegistry::ActivationRate ||
      mjcb_passive != &CallbackRegistry::PassiveForce) {
    throw std::logic_error(
        "CallbackRegistry: mjcb_act_dyn / mjcb_passive were set by someone else");
  }
}

void Unregister(const mjModel* m) {
  if (m == nullptr) return;
  RegistryState& state = State();
  std::lock_guard<std::mutex> lock(state.mutex);
  state.routes.erase(m);
  routing_generation.fetch_add(1, std::memory_order_release);
}

}  // namespace

CallbackRegistry::Registration CallbackRegistry::Register(
    const mjModel* m, int load_dof, const std::vector<const ActuatorPlugin*>& plugins) {
  if (load_dof < 0 || load_dof >= m->nv) throw std::logic_error("CallbackRegistry: dof out of range");
  auto routes = std::make_unique<Routes>();
  routes->by_actuator.assign(m->nu, nullptr);
  routes->forces = plugins;
  routes->load_dof = load_dof;
  for (const ActuatorPlugin* plugin : plugins) {
    for (int id : plugin->actuators()) {
      if (id < 0 || id >= m->nu) throw std::logic_error("CallbackRegistry: actuator id out of range");
      if (routes->by_actuator[id] != nullptr) {
        throw std::logic_error("CallbackRegistry: actuator claimed by two plugins");
      }
      routes->by_actuator[id] = plugin;
    }
  }
  RequireOurCallbacks();
  RegistryState& state = State();
  std::lock_guard<std::mutex> lock(state.mutex);
  if (!state.routes.emplace(m, std::move(routes)).second) {
    throw std::logic_error("CallbackRegistry: model registered twice");
  }
  routing_generation.fetch_add(1, std::memory_order_release);
  return Registration(m);
}

mjtNum CallbackRegistry::ActivationRate(const mjModel* m, const mjData* d, int actuator) {
  const ActuatorPlugin* owner = Owner(m, actuator);
  return owner == nullptr ? 0 : owner->ActivationRate(m, d, actuator);
}

void CallbackRegistry::PassiveForce(const mjModel* m, mjData* d) {
  const Routes* routes = Lookup(m).routes;
  if (routes == nullptr) return;
  // Summed first, then added once: spring-damper + (sum of the plugins' forces), the grouping
  // every recorded trace was computed with.
  mjtNum force = 0;
  for (const ActuatorPlugin* plugin : routes->forces) force += plugin->LoadForce(d);
  d->qfrc_passive[routes->load_dof] += force;
}

CallbackRegistry::Registration::~Registration() { Unregister(model_); }

CallbackRegistry::Registration::Registration(Registration&& other) noexcept
    : model_(std::exchange(other.model_, nullptr)) {}

CallbackRegistry::Registration& CallbackRegistry::Registration::operator=(
    Registration&& other) noexcept {
  if (this != &other) {
    Unregister(model_);
    model_ = std::exchange(other.model_, nullptr);
  }
  return *this;
}

}  // namespace nhms

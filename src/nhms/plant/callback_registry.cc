#include "nhms/plant/callback_registry.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace nhms {
namespace {

// One model's routing: per load, its plugins in the order their forces are summed and its dof.
struct Routes {
  std::vector<CallbackRegistry::Load> loads;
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

// The thread's last lookup: one model's routes (null when nobody registered the model), valid
// while routing_generation has not changed.
struct LookupCache {
  const mjModel* model = nullptr;
  const Routes* routes = nullptr;
  std::uint64_t generation = 0;  // 0: never valid
};
thread_local LookupCache last_lookup;

// The slow path, once per thread and model or after a registration changed.
[[gnu::noinline]] void Refresh(const mjModel* m) {
  RegistryState& state = State();
  std::lock_guard<std::mutex> lock(state.mutex);
  const auto found = state.routes.find(m);
  last_lookup.model = m;
  last_lookup.routes = found == state.routes.end() ? nullptr : found->second.get();
  last_lookup.generation = routing_generation.load(std::memory_order_relaxed);
}

// On the hot path (RK4 asks at four stages of every step): a hit is two compares and one atomic
// load.
inline const Routes* RoutesOf(const mjModel* m) {
  if (last_lookup.model != m ||
      last_lookup.generation != routing_generation.load(std::memory_order_acquire)) {
    Refresh(m);
  }
  return last_lookup.routes;
}

// MuJoCo reads the callback pointer without synchronisation, so it is written once, during
// static initialisation while the process has one thread, never while a model may be stepping.
// A function someone else installed first is left alone; Register then refuses to run.
const bool kCallbackInstalled = [] {
  if (mjcb_passive == nullptr) mjcb_passive = &CallbackRegistry::PassiveForce;
  return true;
}();

void Unregister(const mjModel* m) {
  if (m == nullptr) return;
  RegistryState& state = State();
  std::lock_guard<std::mutex> lock(state.mutex);
  state.routes.erase(m);
  routing_generation.fetch_add(1, std::memory_order_release);
}

}  // namespace

CallbackRegistry::Registration CallbackRegistry::Register(const mjModel* m,
                                                          const std::vector<Load>& loads) {
  if (!(m->opt.disableflags & mjDSBL_ACTUATION)) {
    throw std::logic_error("CallbackRegistry: MuJoCo's actuator stage must be disabled");
  }
  std::vector<bool> claimed(m->nu, false);
  for (const Load& load : loads) {
    if (load.dof < 0 || load.dof >= m->nv) {
      throw std::logic_error("CallbackRegistry: dof out of range");
    }
    for (const ActuatorPlugin* plugin : load.plugins) {
      for (int id : plugin->actuators()) {
        if (id < 0 || id >= m->nu) {
          throw std::logic_error("CallbackRegistry: actuator id out of range");
        }
        if (claimed[id])
          throw std::logic_error("CallbackRegistry: actuator claimed by two plugins");
        claimed[id] = true;
      }
    }
  }
  if (mjcb_passive != &CallbackRegistry::PassiveForce) {
    throw std::logic_error("CallbackRegistry: mjcb_passive was set by someone else");
  }
  auto routes = std::make_unique<Routes>();
  routes->loads = loads;
  RegistryState& state = State();
  std::lock_guard<std::mutex> lock(state.mutex);
  if (!state.routes.emplace(m, std::move(routes)).second) {
    throw std::logic_error("CallbackRegistry: model registered twice");
  }
  routing_generation.fetch_add(1, std::memory_order_release);
  return Registration(m);
}

void CallbackRegistry::PassiveForce(const mjModel* m, mjData* d) {
  const Routes* routes = RoutesOf(m);
  if (routes == nullptr) return;
  // Per load, summed first, then added once: spring-damper + (sum of the plugins' forces), the
  // grouping every recorded trace was computed with.
  for (const Load& load : routes->loads) {
    mjtNum force = 0;
    for (const ActuatorPlugin* plugin : load.plugins) force += plugin->Evaluate(d, d->act_dot);
    d->qfrc_passive[load.dof] += force;
  }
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

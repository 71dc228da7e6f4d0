// The FMI 2.0 co-simulation API of an nhms plant's FMU (docs/fmu.md) over FmuInstance: every call
// catches what the instance throws and hands its one line to the importer's logger with
// fmi2Error, so nothing an importer passes crashes it. The headers are fmpy's copy of the
// standard's (cmake/Fmi.cmake).

#include <fmi2Functions.h>
// In libnhms_fmu_core each function's name is prefixed nhms_fmu_ (fmi2_exports.cc passes the
// unprefixed ones on); fmpy's header names every function through fmi2FullName.
#ifdef NHMS_FMU_CORE
#undef fmi2FullName
#define fmi2FullName(name) nhms_fmu_##name
#endif

#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "nhms/core/errors.h"
#include "nhms/fmu/fmu_instance.h"

namespace {

struct Component {
  std::string name;
  fmi2CallbackFunctions callbacks;
  bool logging_on = false;
  std::unique_ptr<nhms::FmuInstance> instance;
};

struct StateBox {
  nhms::FmuInstance::State state;
  std::string serialized;  // filled by fmi2SerializedFMUstateSize
};

// The logger takes a printf format: the message goes as one, its '%' doubled.
void Log(const fmi2CallbackFunctions& callbacks, const std::string& instance, fmi2Status status,
         const std::string& message) {
  if (callbacks.logger == nullptr) return;
  std::string format;
  for (char ch : message) format += ch == '%' ? "%%" : std::string(1, ch);
  callbacks.logger(callbacks.componentEnvironment, instance.c_str(), status, "logStatusError",
                   format.c_str());
}

// "CALL: what", unless what names the call itself already.
std::string Message(const char* call, const char* kind, const char* what) {
  const std::string text = std::string(kind) + what;
  return text.rfind(call, 0) == 0 ? text : std::string(call) + ": " + text;
}

// Runs body on the component; an exception becomes a logged fmi2Error.
template <typename Body>
fmi2Status Guarded(fmi2Component c, const char* call, Body body) {
  if (c == nullptr) return fmi2Error;
  auto& component = *static_cast<Component*>(c);
  try {
    body(component);
    return fmi2OK;
  } catch (const nhms::InputError& e) {
    Log(component.callbacks, component.name, fmi2Error, Message(call, "", e.what()));
  } catch (const nhms::RuntimeFault& e) {
    Log(component.callbacks, component.name, fmi2Error, Message(call, "plant fault: ", e.what()));
  } catch (const std::exception& e) {
    Log(component.callbacks, component.name, fmi2Error,
        Message(call, "bug: an exception escaped: ", e.what()));
  } catch (...) {
    Log(component.callbacks, component.name, fmi2Error,
        std::string(call) + ": bug: an unknown exception escaped");
  }
  return fmi2Error;
}

// The arrays of a get or set call: InputError if nvr > 0 and either is NULL.
void RequireArrays(size_t nvr, const void* vr, const void* values) {
  if (nvr > 0 && (vr == nullptr || values == nullptr)) {
    throw nhms::InputError("vr and value must not be NULL when nvr > 0");
  }
}

fmi2Status NoVariables(fmi2Component c, const char* call, size_t nvr) {
  return Guarded(c, call, [&](Component&) {
    if (nvr > 0) throw nhms::InputError("this FMU has Real variables only");
  });
}

fmi2Status Unsupported(fmi2Component c, const char* call, const char* why) {
  return Guarded(c, call, [&](Component&) { throw nhms::InputError(why); });
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform() { return fmi2TypesPlatform; }

const char* fmi2GetVersion() { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t, const fmi2String[]) {
  return Guarded(c, "fmi2SetDebugLogging",
                 [&](Component& component) { component.logging_on = loggingOn == fmi2True; });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean,
                              fmi2Boolean loggingOn) {
  if (functions == nullptr) return nullptr;
  const std::string name = instanceName != nullptr ? instanceName : "";
  try {
    if (fmuType != fmi2CoSimulation) {
      throw nhms::InputError(
          "this FMU is for co-simulation only (fmuType must be fmi2CoSimulation)");
    }
    if (fmuGUID == nullptr || fmuResourceLocation == nullptr) {
      throw nhms::InputError("fmuGUID and fmuResourceLocation must be given");
    }
    auto component = std::make_unique<Component>();
    component->name = name;
    component->callbacks = *functions;
    component->logging_on = loggingOn == fmi2True;
    component->instance = std::make_unique<nhms::FmuInstance>(fmuGUID, fmuResourceLocation);
    return component.release();
  } catch (const std::exception& e) {
    Log(*functions, name, fmi2Error, std::string("fmi2Instantiate: ") + e.what());
  } catch (...) {
    Log(*functions, name, fmi2Error, "fmi2Instantiate: bug: an unknown exception escaped");
  }
  return nullptr;
}

void fmi2FreeInstance(fmi2Component c) { delete static_cast<Component*>(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real startTime,
                               fmi2Boolean, fmi2Real) {
  return Guarded(c, "fmi2SetupExperiment",
                 [&](Component& component) { component.instance->SetupExperiment(startTime); });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return Guarded(c, "fmi2EnterInitializationMode",
                 [&](Component& component) { component.instance->EnterInitializationMode(); });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return Guarded(c, "fmi2ExitInitializationMode",
                 [&](Component& component) { component.instance->ExitInitializationMode(); });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return Guarded(c, "fmi2Terminate", [](Component&) {});
}

fmi2Status fmi2Reset(fmi2Component c) {
  return Guarded(c, "fmi2Reset", [](Component& component) { component.instance->Reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  return Guarded(c, "fmi2GetReal", [&](Component& component) {
    RequireArrays(nvr, vr, value);
    for (size_t i = 0; i < nvr; ++i) value[i] = component.instance->GetReal(vr[i]);
  });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  return Guarded(c, "fmi2SetReal", [&](Component& component) {
    RequireArrays(nvr, vr, value);
    for (size_t i = 0; i < nvr; ++i) component.instance->SetReal(vr[i], value[i]);
  });
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2Integer[]) {
  return NoVariables(c, "fmi2GetInteger", nvr);
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2Boolean[]) {
  return NoVariables(c, "fmi2GetBoolean", nvr);
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2String[]) {
  return NoVariables(c, "fmi2GetString", nvr);
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference[], size_t nvr,
                          const fmi2Integer[]) {
  return NoVariables(c, "fmi2SetInteger", nvr);
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[], size_t nvr,
                          const fmi2Boolean[]) {
  return NoVariables(c, "fmi2SetBoolean", nvr);
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], size_t nvr,
                         const fmi2String[]) {
  return NoVariables(c, "fmi2SetString", nvr);
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return Guarded(c, "fmi2GetFMUstate", [&](Component& component) {
    if (FMUstate == nullptr) throw nhms::InputError("FMUstate must not be NULL");
    nhms::FmuInstance::State state = component.instance->GetState();
    if (*FMUstate != nullptr) {
      *static_cast<StateBox*>(*FMUstate) = {std::move(state), {}};
    } else {
      *FMUstate = new StateBox{std::move(state), {}};
    }
  });
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
  return Guarded(c, "fmi2SetFMUstate", [&](Component& component) {
    if (FMUstate == nullptr) throw nhms::InputError("FMUstate must not be NULL");
    component.instance->SetState(static_cast<StateBox*>(FMUstate)->state);
  });
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return Guarded(c, "fmi2FreeFMUstate", [&](Component&) {
    if (FMUstate == nullptr) return;
    delete static_cast<StateBox*>(*FMUstate);
    *FMUstate = nullptr;
  });
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t* size) {
  return Guarded(c, "fmi2SerializedFMUstateSize", [&](Component& component) {
    if (FMUstate == nullptr || size == nullptr) {
      throw nhms::InputError("FMUstate and size must not be NULL");
    }
    auto& box = *static_cast<StateBox*>(FMUstate);
    box.serialized = component.instance->Serialize(box.state);
    *size = box.serialized.size();
  });
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte bytes[],
                                 size_t size) {
  return Guarded(c, "fmi2SerializeFMUstate", [&](Component& component) {
    if (FMUstate == nullptr || bytes == nullptr) {
      throw nhms::InputError("FMUstate and serializedState must not be NULL");
    }
    auto& box = *static_cast<StateBox*>(FMUstate);
    if (box.serialized.empty()) box.serialized = component.instance->Serialize(box.state);
    if (size != box.serialized.size()) {
      throw nhms::InputError("size " + std::to_string(size) + " is not the state's " +
                             std::to_string(box.serialized.size()) +
                             " bytes (fmi2SerializedFMUstateSize)");
    }
    std::memcpy(bytes, box.serialized.data(), size);
  });
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* FMUstate) {
  return Guarded(c, "fmi2DeSerializeFMUstate", [&](Component& component) {
    if (serializedState == nullptr || FMUstate == nullptr) {
      throw nhms::InputError("serializedState and FMUstate must not be NULL");
    }
    nhms::FmuInstance::State state =
        component.instance->Deserialize(std::string(serializedState, size));
    if (*FMUstate != nullptr) {
      *static_cast<StateBox*>(*FMUstate) = {std::move(state), {}};
    } else {
      *FMUstate = new StateBox{std::move(state), {}};
    }
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[],
                                        fmi2Real[]) {
  return Unsupported(c, "fmi2GetDirectionalDerivative",
                     "no directional derivatives (providesDirectionalDerivative is false)");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
  return Unsupported(c, "fmi2SetRealInputDerivatives",
                     "inputs are held over each step (canInterpolateInputs is false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2Integer[], fmi2Real[]) {
  return Unsupported(c, "fmi2GetRealOutputDerivatives",
                     "no output derivatives (maxOutputDerivativeOrder is 0)");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean) {
  return Guarded(c, "fmi2DoStep", [&](Component& component) {
    component.instance->DoStep(currentCommunicationPoint, communicationStepSize);
  });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  return Unsupported(c, "fmi2CancelStep", "doStep is synchronous (canRunAsynchronuously false)");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return Unsupported(c, "fmi2GetStatus", "doStep is synchronous: no pending status");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return Guarded(c, "fmi2GetRealStatus", [&](Component& component) {
    if (s != fmi2LastSuccessfulTime || value == nullptr) {
      throw nhms::InputError("only fmi2LastSuccessfulTime is a Real status");
    }
    *value = component.instance->time();
  });
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return Unsupported(c, "fmi2GetIntegerStatus", "no Integer status");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return Guarded(c, "fmi2GetBooleanStatus", [&](Component&) {
    if (s != fmi2Terminated || value == nullptr) {
      throw nhms::InputError("only fmi2Terminated is a Boolean status");
    }
    *value = fmi2False;  // the plant never ends a simulation of its own accord
  });
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return Unsupported(c, "fmi2GetStringStatus", "no String status");
}

}  // extern "C"

// The FMU's binaries/linux64/nhms_fmu.so: the FMI 2.0 functions an importer looks up, each passing
// its call on to libnhms_fmu_core (fmi2_functions.cc compiled with the function prefix
// nhms_fmu_). The core is found by its soname, so every nhms FMU loaded into one process (each
// extracted to a folder of its own, so each nhms_fmu.so a file of its own) shares one core, hence
// one registry of MuJoCo's process-wide plugin callback (plant/callback_registry.h), as they share
// one libmujoco.

#include <fmi2FunctionTypes.h>
#include <fmi2TypesPlatform.h>

// fmi2X(params) { return nhms_fmu_fmi2X(args); }
#define NHMS_FORWARD(R, name, params, args) \
  extern "C" name##TYPE nhms_fmu_##name;    \
  extern "C" R name params { return nhms_fmu_##name args; }

using fmi2ValueReferences = const fmi2ValueReference*;

NHMS_FORWARD(const char*, fmi2GetTypesPlatform, (), ())
NHMS_FORWARD(const char*, fmi2GetVersion, (), ())
NHMS_FORWARD(fmi2Status, fmi2SetDebugLogging,
             (fmi2Component c, fmi2Boolean on, size_t n, const fmi2String categories[]),
             (c, on, n, categories))
NHMS_FORWARD(fmi2Component, fmi2Instantiate,
             (fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
              const fmi2CallbackFunctions* functions, fmi2Boolean visible, fmi2Boolean logging),
             (name, type, guid, resources, functions, visible, logging))
NHMS_FORWARD(void, fmi2FreeInstance, (fmi2Component c), (c))
NHMS_FORWARD(fmi2Status, fmi2SetupExperiment,
             (fmi2Component c, fmi2Boolean tolerance_defined, fmi2Real tolerance, fmi2Real start,
              fmi2Boolean stop_defined, fmi2Real stop),
             (c, tolerance_defined, tolerance, start, stop_defined, stop))
NHMS_FORWARD(fmi2Status, fmi2EnterInitializationMode, (fmi2Component c), (c))
NHMS_FORWARD(fmi2Status, fmi2ExitInitializationMode, (fmi2Component c), (c))
NHMS_FORWARD(fmi2Status, fmi2Terminate, (fmi2Component c), (c))
NHMS_FORWARD(fmi2Status, fmi2Reset, (fmi2Component c), (c))
NHMS_FORWARD(fmi2Status, fmi2GetReal,
             (fmi2Component c, fmi2ValueReferences vr, size_t n, fmi2Real value[]),
             (c, vr, n, value))
NHMS_FORWARD(fmi2Status, fmi2GetInteger,
             (fmi2Component c, fmi2ValueReferences vr, size_t n, fmi2Integer value[]),
             (c, vr, n, value))
NHMS_FORWARD(fmi2Status, fmi2GetBoolean,
             (fmi2Component c, fmi2ValueReferences vr, size_t n, fmi2Boolean value[]),
             (c, vr, n, value))
NHMS_FORWARD(fmi2Status, fmi2GetString,
             (fmi2Component c, fmi2ValueReferences vr, size_t n, fmi2String value[]),
             (c, vr, n, value))
NHMS_FORWARD(fmi2Status, fmi2SetReal,
             (fmi2Component c, fmi2ValueReferences vr, size_t n, const fmi2Real value[]),
             (c, vr, n, value))
NHMS_FORWARD(fmi2Status, fmi2SetInteger,
             (fmi2Component c, fmi2ValueReferences vr, size_t n, const fmi2Integer value[]),
             (c, vr, n, value))
NHMS_FORWARD(fmi2Status, fmi2SetBoolean,
             (fmi2Component c, fmi2ValueReferences vr, size_t n, const fmi2Boolean value[]),
             (c, vr, n, value))
NHMS_FORWARD(fmi2Status, fmi2SetString,
             (fmi2Component c, fmi2ValueReferences vr, size_t n, const fmi2String value[]),
             (c, vr, n, value))
NHMS_FORWARD(fmi2Status, fmi2GetFMUstate, (fmi2Component c, fmi2FMUstate* state), (c, state))
NHMS_FORWARD(fmi2Status, fmi2SetFMUstate, (fmi2Component c, fmi2FMUstate state), (c, state))
NHMS_FORWARD(fmi2Status, fmi2FreeFMUstate, (fmi2Component c, fmi2FMUstate* state), (c, state))
NHMS_FORWARD(fmi2Status, fmi2SerializedFMUstateSize,
             (fmi2Component c, fmi2FMUstate state, size_t* size), (c, state, size))
NHMS_FORWARD(fmi2Status, fmi2SerializeFMUstate,
             (fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size),
             (c, state, bytes, size))
NHMS_FORWARD(fmi2Status, fmi2DeSerializeFMUstate,
             (fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* state),
             (c, bytes, size, state))
NHMS_FORWARD(fmi2Status, fmi2GetDirectionalDerivative,
             (fmi2Component c, fmi2ValueReferences unknown, size_t n_unknown,
              fmi2ValueReferences known, size_t n_known, const fmi2Real seed[],
              fmi2Real sensitivity[]),
             (c, unknown, n_unknown, known, n_known, seed, sensitivity))
NHMS_FORWARD(fmi2Status, fmi2SetRealInputDerivatives,
             (fmi2Component c, fmi2ValueReferences vr, size_t n, const fmi2Integer order[],
              const fmi2Real value[]),
             (c, vr, n, order, value))
NHMS_FORWARD(fmi2Status, fmi2GetRealOutputDerivatives,
             (fmi2Component c, fmi2ValueReferences vr, size_t n, const fmi2Integer order[],
              fmi2Real value[]),
             (c, vr, n, order, value))
NHMS_FORWARD(fmi2Status, fmi2DoStep,
             (fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_set_prior),
             (c, t, h, no_set_prior))
NHMS_FORWARD(fmi2Status, fmi2CancelStep, (fmi2Component c), (c))
NHMS_FORWARD(fmi2Status, fmi2GetStatus,
             (fmi2Component c, const fmi2StatusKind s, fmi2Status* value), (c, s, value))
NHMS_FORWARD(fmi2Status, fmi2GetRealStatus,
             (fmi2Component c, const fmi2StatusKind s, fmi2Real* value), (c, s, value))
NHMS_FORWARD(fmi2Status, fmi2GetIntegerStatus,
             (fmi2Component c, const fmi2StatusKind s, fmi2Integer* value), (c, s, value))
NHMS_FORWARD(fmi2Status, fmi2GetBooleanStatus,
             (fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value), (c, s, value))
NHMS_FORWARD(fmi2Status, fmi2GetStringStatus,
             (fmi2Component c, const fmi2StatusKind s, fmi2String* value), (c, s, value))

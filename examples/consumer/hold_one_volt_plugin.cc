// hold_one_volt.cc's work as a C function in a shared object: the load's position (m) after 1 V
// for 1 s on the model at `model_path`, or NaN if the model does not load.
#include <limits>

#include "nhms/core/errors.h"
#include "nhms/plant/plant.h"

extern "C" double nhms_hold_one_volt(const char* model_path) {
  try {
    const auto plant = nhms::Plant::FromFile(model_path);
    plant->AdvanceVoltage(1.0, 1.0);
    return plant->Truth().y;
  } catch (const nhms::InputError&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

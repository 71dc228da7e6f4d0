#pragma once
// What a controller gets once per control period, as _nhms.Sample: the sensor sample and the
// reference it tracks (control/controller.h's Update takes the two).

#include <pybind11/pybind11.h>

#include "nhms/core/signals.h"

namespace nhms::python {

struct ControllerInput {
  SensorSample sensor;
  Reference reference;
};

// A controller state as a dict: t, y_r, dy_r, ddy_r, the estimates
// (core/controller_state_fields.h), p_l_desired, u, setpoints_refused. controller_bindings.cc.
pybind11::dict ControllerStateDict(const ControllerState& s);

}  // namespace nhms::python

#pragma once
// The MJCF model of a datasheet: the layout of models/nhms.xml (RK4 at 0.25 ms, no contacts, the
// actuator stage off, the five state actuators per cylinder), every derived value commented with
// the figure it came from. Numbers are written to 6 significant digits, as MuJoCo writes a model
// back.

#include <string>

#include "nhms/datasheet/datasheet.h"

namespace nhms {

std::string WriteMjcf(const Datasheet& datasheet);

// 6 significant digits, the shortest way ("0.000946", "3.56e-07", "502.655").
std::string MjcfNumber(double value);

}  // namespace nhms

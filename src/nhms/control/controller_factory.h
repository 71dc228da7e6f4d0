#pragma once
// Builds a controller by its name on the command line (docs/interfaces.md: casc-lugre, casc, pi,
// bs2, casc-ff).

#include <memory>
#include <string>
#include <vector>

#include "nhms/control/controller.h"
#include "nhms/control/controller_config.h"

namespace nhms {

// The names MakeController accepts, in the order they are listed in messages.
const std::vector<std::string>& ControllerNames();

// The names joined by `separator`, for help texts and messages ("casc-lugre | casc | ...").
std::string JoinedControllerNames(const std::string& separator);

// Throws InputError naming `name` and the valid names if it is not one of them.
void RequireControllerName(const std::string& name);

// Throws as RequireControllerName does.
std::unique_ptr<Controller> MakeController(const std::string& name, const ControllerConfig& config);

}  // namespace nhms

#pragma once
// Packs an nhms model into an FMI 2.0 co-simulation FMU (docs/fmu.md): modelDescription.xml
// generated from it, the model itself as resources/model.xml, the shared library and the
// libraries it needs in binaries/linux64/.

#include <string>

#include "nhms/core/control_period.h"

namespace nhms {

// The default experiment's communication step when the model has no other say: nhms's control
// period (200 Hz), if it is a whole number of the model's timesteps, else one timestep.
inline constexpr double kFmuDefaultStepS = kDefaultControlPeriodS;
inline constexpr double kFmuDefaultStopS = 10;  // s

// Loads and checks the model (InputError naming it as nhms-sim would), then writes the FMU to
// fmu_path with every file of binaries_dir (nhms_fmu.so and the libraries beside it).
void PackFmu(const std::string& model_path, const std::string& fmu_path,
             const std::string& binaries_dir);

// Where a program at `program_path` finds the FMU's binaries: <program dir>/../<libdir>/nhms/
// fmu/linux64, in the build tree and in an installed prefix alike.
std::string FmuBinariesDirFor(const std::string& program_path);

}  // namespace nhms

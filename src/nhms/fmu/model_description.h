#pragma once
// modelDescription.xml of an nhms plant's FMI 2.0 co-simulation FMU (docs/fmu.md), and the GUID
// that ties the FMU to its model: the FMU's library recomputes it from the model it carries and
// refuses an importer that asks for another.

#include <string>

#include "nhms/plant/plant.h"

namespace nhms {

// The shared library's name in binaries/linux64/ (without ".so"), for every nhms FMU.
inline constexpr char kFmuModelIdentifier[] = "nhms_fmu";
// Where the FMU carries its model: resources/ + this.
inline constexpr char kFmuModelResource[] = "model.xml";

// "{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}" from the model file's bytes and the FMU's variable
// layout version: another model, or the same one edited, gets another GUID.
std::string FmuGuid(const std::string& model_text);

// The XML for `plant`, loaded from a file whose bytes are model_text; the default experiment
// steps `step_s` (a whole number of the model's timesteps) from 0 to `stop_s`.
std::string ModelDescriptionXml(const Plant& plant, const std::string& model_text, double step_s,
                                double stop_s);

}  // namespace nhms

#pragma once
// The fitted model: the start model's file with each fitted value put in its place (a custom
// numeric's data, the load's inertial mass, the joint's stiffness or damping) and a comment
// beside it saying it was fitted, from which record, and what the start was. Everything else,
// comments included, stays as it was.

#include <string>
#include <vector>

#include "nhms/identification/fit.h"

namespace nhms {

// InputError naming the model when a fitted parameter's place cannot be found in its text (the
// model names the mass or joint another way than models/nhms.xml and nhms-model do).
std::string WriteFittedModel(const std::string& start_model_path,
                             const std::vector<FittedParameter>& fitted,
                             const std::string& record_source);

}  // namespace nhms

#pragma once
// MuJoCo reports trouble through a process-global warning hook; its default prints to stdout and
// appends to MUJOCO_LOG.TXT in the working directory. Plants turn warnings into errors instead
// (InputError at load, RuntimeFault while stepping), so they only need the text.

#include <string>

namespace nhms {

// Routes MuJoCo's warnings of the calling thread into a buffer that TakeMujocoWarning() empties.
// Leaves a handler someone else installed alone. Idempotent.
void CaptureMujocoWarnings();

// The warnings captured on this thread since the last call, joined by "; " ("" if none).
std::string TakeMujocoWarning();

}  // namespace nhms

#pragma once
// The two kinds of failure every nhms program distinguishes, and the exit codes they map to
// (docs/interfaces.md): bad input is the user's to fix, a runtime fault is the experiment's.
#include <stdexcept>
#include <string>

namespace nhms {

enum ExitCode : int {
  kExitOk = 0,
  kExitBadInput = 2,  // flag, config, model, CSV, message that does not decode
  kExitFault = 3,     // state not finite, lockstep peer silent, child process died
};

// Bad input. The message is one line that names the thing and where it is,
// e.g. "models/nhms.xml: custom numeric 'beta' must be > 0 (got -1)".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A fault at run time. The message says when (simulation time) and what (state).
class RuntimeFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nhms

#pragma once
// The message key of the programs a test starts by hand: the user's key file, which the tests'
// environment keeps under the build (XDG_CONFIG_HOME, tests/CMakeLists.txt). A test's transport
// that sends to them as a party of the rig signs with it (SignAsTheRig).

#include "nhms/transport/message_key.h"
#include "nhms/transport/transport.h"

namespace nhms::test {

inline MessageKey RigKey() {
  bool created = false;
  return LoadOrCreateKeyFile(DefaultKeyFilePath(), /*make_directories=*/true, &created);
}

inline void SignAsTheRig(Transport& transport) { transport.Authenticate(RigKey()); }

}  // namespace nhms::test

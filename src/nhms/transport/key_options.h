#pragma once
// How an nhms program on LCM gets its message key (docs/interfaces.md, authentication), in this
// order: --insecure (none: nothing signed or checked), --key FILE, the pipe nhms-run hands its
// children ($NHMS_KEY_FD), else the user's key file (DefaultKeyFilePath), created on first use.

#include <optional>
#include <string>

#include "nhms/transport/message_key.h"

namespace CLI {
class App;
}

namespace nhms {

class Transport;

// nhms-run gives each child the read end of a pipe holding the run's key as this descriptor,
// named in $NHMS_KEY_FD; an outside controller of an --insecure run gets $NHMS_INSECURE=1.
constexpr int kKeyDescriptor = 3;
constexpr char kKeyDescriptorVariable[] = "NHMS_KEY_FD";
constexpr char kInsecureVariable[] = "NHMS_INSECURE";

struct KeyFlags {
  std::string key_file;   // --key FILE; empty: $NHMS_KEY_FD, else the user's key file
  bool insecure = false;  // --insecure
};

// Adds --key FILE and --insecure (which exclude each other) to `app`.
void AddKeyFlags(CLI::App& app, KeyFlags& flags);

struct MessageKeyChoice {
  std::optional<MessageKey> key;  // none: --insecure
  // For start lines: "messages signed (key file F)", or the loud kInsecureWarning.
  std::string description;
};

// "INSECURE (--insecure): messages are neither signed nor checked, any process on this machine
// can move the load": every start line of an insecure program, and its status, say so.
extern const char kInsecureWarning[];

// The key the flags choose; InputError (message_key.h) when it cannot be had. Says on stderr, as
// `program`, that it created a key file, and warns (kInsecureWarning) when insecure.
MessageKeyChoice ChooseMessageKey(const KeyFlags& flags, const std::string& program);

// Authenticates `transport` under the choice's key; an insecure choice leaves it as it is.
void ApplyMessageKey(const MessageKeyChoice& choice, Transport& transport);

}  // namespace nhms

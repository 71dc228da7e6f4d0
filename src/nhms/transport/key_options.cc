#include "nhms/transport/key_options.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "nhms/core/errors.h"
#include "nhms/transport/transport.h"

namespace nhms {

const char kInsecureWarning[] =
    "INSECURE (--insecure): messages are neither signed nor checked, any process on this machine "
    "can move the load";

void AddKeyFlags(CLI::App& app, KeyFlags& flags) {
  auto* key = app.add_option("--key", flags.key_file,
                             "message key file: signs and checks every message (HMAC-SHA-256; "
                             "default $XDG_CONFIG_HOME/nhms/key, else ~/.config/nhms/key; "
                             "created with mode 0600 if missing)");
  auto* insecure = app.add_flag("--insecure", flags.insecure,
                                "a demo without keys: no message is signed or checked, so any "
                                "process on this machine can move the load");
  insecure->excludes(key);
}

MessageKeyChoice ChooseMessageKey(const KeyFlags& flags, const std::string& program) {
  MessageKeyChoice choice;
  if (flags.insecure) {
    choice.description = kInsecureWarning;
    std::fprintf(stderr, "%s: %s\n", program.c_str(), kInsecureWarning);
    return choice;
  }
  const char* fd_text = std::getenv(kKeyDescriptorVariable);
  if (flags.key_file.empty() && fd_text != nullptr) {
    const std::string source = std::string("the key of $") + kKeyDescriptorVariable + "=" + fd_text;
    char* end = nullptr;
    const long fd = std::strtol(fd_text, &end, 10);
    if (*fd_text == '\0' || *end != '\0' || fd < 0 || fd > 1024) {
      throw InputError(source + ": not a descriptor number");
    }
    choice.key = ReadKeyFromDescriptor(static_cast<int>(fd), source);
    unsetenv(kKeyDescriptorVariable);  // read and closed: no child of this one may look for it
    choice.description = "messages signed (the key nhms-run handed on)";
    return choice;
  }
  const std::string path = flags.key_file.empty() ? DefaultKeyFilePath() : flags.key_file;
  bool created = false;
  // The user's key file may need its directories; a named one's must exist (a typo makes none).
  choice.key = LoadOrCreateKeyFile(path, /*make_directories=*/flags.key_file.empty(), &created);
  if (created) {
    std::fprintf(stderr,
                 "%s: created the key file %s (mode 0600): this user's nhms programs "
                 "sign with it unless told otherwise\n",
                 program.c_str(), path.c_str());
  }
  choice.description = "messages signed (key file " + path + ")";
  return choice;
}

void ApplyMessageKey(const MessageKeyChoice& choice, Transport& transport) {
  if (choice.key) transport.Authenticate(*choice.key);
}

}  // namespace nhms

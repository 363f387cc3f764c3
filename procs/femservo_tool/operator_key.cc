#include "procs/femservo_tool/operator_key.h"

#include <cstdio>

#include "procs/runtime/command_authority.h"

namespace femservo::tool {

std::optional<CommandKey> LoadOperatorKey(const std::string& cli_key_file, const char* tool) {
  const std::string file = FindToolKeyFile(cli_key_file);
  if (file.empty()) {
    std::string host;
    try {
      host = HostKeyPath();
    } catch (const std::exception&) {
      host = "(no HOME)";
    }
    std::fprintf(stderr,
                 "femservo %s: no command key (no --key-file, no $FEMSERVO_KEY_FILE, no host key %s): sending it "
                 "unsigned, which only an unauthenticated system takes\n",
                 tool, host.c_str());
    return std::nullopt;
  }
  return CommandKey::LoadFile(file);
}

}  // namespace femservo::tool

// femservo keygen FILE: a new GRIPPER_CMD key (procs/runtime/command_key.h).
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "procs/femservo_tool/commands.h"
#include "procs/runtime/command_key.h"

namespace femservo::tool {

void AddKeygenCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("keygen", "write a new random GRIPPER_CMD key (64 hex chars, mode 0600) to FILE");
  auto file = std::make_shared<std::string>();
  cmd->add_option("FILE", *file, "the key file to create (must not exist)")->required();
  cmd->callback([rc, file] {
    try {
      CommandKey::Generate().SaveNew(*file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "femservo keygen: %s\n", e.what());
      *rc = 1;
      return;
    }
    std::printf("wrote %s (mode 0600); give the same file to the controller and robot_bridge "
                "(key_file, or the deployment's key_file)\n", file->c_str());
    *rc = 0;
  });
}

}  // namespace femservo::tool

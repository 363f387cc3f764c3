#include "procs/runtime/gripper_cmd_auth.h"

namespace femservo {

std::vector<uint8_t> GripperCmdSignedBytes(const gripper_cmd_t& cmd) {
  gripper_cmd_t unsigned_cmd = cmd;
  unsigned_cmd.mac_size = 0;
  unsigned_cmd.mac.clear();
  std::vector<uint8_t> bytes(static_cast<size_t>(unsigned_cmd.getEncodedSize()));
  unsigned_cmd.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

void SignGripperCmd(const CommandKey& key, gripper_cmd_t* cmd) {
  const std::vector<uint8_t> bytes = GripperCmdSignedBytes(*cmd);
  const CommandKey::Mac mac = key.Compute(bytes.data(), bytes.size());
  cmd->mac.assign(mac.begin(), mac.end());
  cmd->mac_size = static_cast<int32_t>(mac.size());
}

std::optional<std::string> CheckGripperCmdMac(const CommandKey& key, const gripper_cmd_t& cmd) {
  if (cmd.mac_size == 0) return std::string("no mac (this bridge requires authenticated commands)");
  if (cmd.mac_size != static_cast<int32_t>(CommandKey::kMacSize) || cmd.mac.size() != CommandKey::kMacSize) {
    return "mac_size " + std::to_string(cmd.mac_size) + ", expected 32";
  }
  const std::vector<uint8_t> bytes = GripperCmdSignedBytes(cmd);
  if (!key.Verify(bytes.data(), bytes.size(), cmd.mac.data())) return std::string("bad mac (wrong key or altered command)");
  return std::nullopt;
}

}  // namespace femservo

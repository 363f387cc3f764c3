#pragma once
/// @file
/// The mac of a GRIPPER_CMD (gripper_cmd_t.mac, issue 9).
///
/// What the mac covers, exactly: the LCM encoding of the message, its 8-byte
/// fingerprint included, with `mac_size = 0` and no mac bytes — that is, the
/// message as it goes on the wire with its last field emptied. Everything a
/// bridge acts on is covered: session, seq, utime, twist, frame, stop, timeout.
/// The mac is HMAC-SHA256 with the deployment's CommandKey; `mac_size` is 32.

#include <optional>
#include <string>
#include <vector>

#include "femservo/gripper_cmd_t.hpp"
#include "procs/runtime/command_key.h"

namespace femservo {

/// The bytes the mac covers (see above).
std::vector<uint8_t> GripperCmdSignedBytes(const gripper_cmd_t& cmd);

/// Sets cmd->mac_size = 32 and cmd->mac to the HMAC of the rest of *cmd.
void SignGripperCmd(const CommandKey& key, gripper_cmd_t* cmd);

/// nullopt when `cmd` carries a valid mac under `key`; otherwise why not
/// ("no mac", "bad mac"), in words fit for a rejection log.
std::optional<std::string> CheckGripperCmdMac(const CommandKey& key, const gripper_cmd_t& cmd);

}  // namespace femservo

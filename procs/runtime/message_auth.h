#pragma once
/// @file
/// The mac of a command message: GRIPPER_CMD, BRIDGE_CMD ARM and TASK carry
/// `int32_t mac_size; byte mac[mac_size]` as their last fields (docs/SECURITY.md).
///
/// What the mac covers, exactly: the LCM encoding of the message, its 8-byte
/// fingerprint included, with `mac_size = 0` and no mac bytes — that is, the
/// message as it goes on the wire with its last field emptied. Every field a
/// receiver acts on is covered (for GRIPPER_CMD: session, seq, utime, twist,
/// frame, stop, timeout; for ARM: its nonce and utime). The mac is
/// HMAC-SHA256 with the deployment's CommandKey; `mac_size` is 32.
///
///   SignMessage(key, &cmd);                         // sender
///   if (auto why = CheckMessageMac(key, cmd)) ...   // receiver: reject, count, log *why

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "procs/runtime/command_key.h"

namespace femservo {

/// The bytes the mac of `msg` covers (see above).
template <class Msg>
std::vector<uint8_t> SignedBytes(const Msg& msg) {
  Msg unsigned_msg = msg;
  unsigned_msg.mac_size = 0;
  unsigned_msg.mac.clear();
  std::vector<uint8_t> bytes(static_cast<size_t>(unsigned_msg.getEncodedSize()));
  unsigned_msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

/// Sets msg->mac_size = 32 and msg->mac to the HMAC of the rest of *msg.
template <class Msg>
void SignMessage(const CommandKey& key, Msg* msg) {
  const std::vector<uint8_t> bytes = SignedBytes(*msg);
  const CommandKey::Mac mac = key.Compute(bytes.data(), bytes.size());
  msg->mac.assign(mac.begin(), mac.end());
  msg->mac_size = static_cast<int32_t>(mac.size());
}

/// Why a (mac_size, mac) pair cannot be valid before any HMAC is computed
/// ("no mac", wrong size), or nullopt.
std::optional<std::string> MacShapeError(int32_t mac_size, size_t mac_bytes);

/// nullopt when `msg` carries a valid mac under `key`; otherwise why not
/// ("no mac", "bad mac"), in words fit for a rejection log.
template <class Msg>
std::optional<std::string> CheckMessageMac(const CommandKey& key, const Msg& msg) {
  if (std::optional<std::string> shape = MacShapeError(msg.mac_size, msg.mac.size())) return shape;
  const std::vector<uint8_t> bytes = SignedBytes(msg);
  if (!key.Verify(bytes.data(), bytes.size(), msg.mac.data())) {
    return std::string("bad mac (wrong key or altered message)");
  }
  return std::nullopt;
}

}  // namespace femservo

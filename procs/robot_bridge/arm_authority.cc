#include "procs/robot_bridge/arm_authority.h"

#include <random>

#include "procs/runtime/message_auth.h"

namespace femservo {

int64_t NewArmNonce() {
  static std::mutex mutex;
  static std::random_device device;  // /dev/urandom on Linux
  std::lock_guard<std::mutex> lock(mutex);
  int64_t n = 0;
  while (n <= 0) {
    const uint64_t hi = device(), lo = device();
    n = static_cast<int64_t>(((hi << 32) | lo) >> 1);
  }
  return n;
}

ArmAuthority::ArmAuthority(std::optional<CommandKey> key, double max_age)
    : key_(std::move(key)), nonce_(NewArmNonce()), freshness_(max_age) {}

std::optional<std::string> ArmAuthority::Why(const bridge_cmd_t& arm, int64_t now_utime) const {
  if (!key_) return std::nullopt;
  if (std::optional<std::string> bad = CheckMessageMac(*key_, arm)) return "ARM " + *bad;
  if (arm.nonce != nonce_.load()) {
    return std::string("ARM answers another challenge (replayed, or sent to an earlier robot_bridge)");
  }
  if (std::optional<std::string> stale = freshness_.Check(arm.header.utime, now_utime)) return "ARM " + *stale;
  return std::nullopt;
}

std::optional<std::string> ArmAuthority::Check(const bridge_cmd_t& arm, int64_t now_utime) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<std::string> why = Why(arm, now_utime);
  if (why) {
    refused_.fetch_add(1);
    return why;
  }
  freshness_.Accept(arm.header.utime);
  nonce_.store(NewArmNonce());
  return std::nullopt;
}

}  // namespace femservo

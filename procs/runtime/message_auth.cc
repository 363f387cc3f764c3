#include "procs/runtime/message_auth.h"

namespace femservo {

std::optional<std::string> MacShapeError(int32_t mac_size, size_t mac_bytes) {
  if (mac_size == 0) return std::string("no mac (commands must be signed with the command key)");
  if (mac_size != static_cast<int32_t>(CommandKey::kMacSize) || mac_bytes != CommandKey::kMacSize) {
    return "mac_size " + std::to_string(mac_size) + ", expected 32";
  }
  return std::nullopt;
}

}  // namespace femservo

#pragma once
/// @file
/// Tells systemd (a unit of Type=notify, as `femservo launch --emit-systemd`
/// writes them) what the process's HEARTBEAT says: READY=1 at the first
/// RUNNING state — started means running, as the launcher waits for it —,
/// WATCHDOG=1 with every heartbeat, STATUS= the state and its detail, and
/// STOPPING=1 at the end. Without $NOTIFY_SOCKET (not under systemd), or in a
/// build without libsystemd, it does nothing.

#include <cstdint>
#include <string>

namespace femservo {

class ServiceNotifier {
 public:
  /// One heartbeat's state (heartbeat_t::STATE_*) and detail.
  void Observe(int8_t state, const std::string& detail);

 private:
  bool ready_sent_ = false;
  std::string last_status_;
};

}  // namespace femservo

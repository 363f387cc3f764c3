#include "procs/runtime/service_notify.h"

#include "femservo/heartbeat_t.hpp"

#ifdef FEMSERVO_HAVE_SYSTEMD
#include <systemd/sd-daemon.h>
#endif

namespace femservo {
namespace {

const char* StateName(int8_t state) {
  switch (state) {
    case heartbeat_t::STATE_STARTING: return "starting";
    case heartbeat_t::STATE_RUNNING: return "running";
    case heartbeat_t::STATE_DEGRADED: return "degraded";
    case heartbeat_t::STATE_FAULT: return "fault";
    case heartbeat_t::STATE_STOPPING: return "stopping";
    default: return "unknown";
  }
}

void Notify(const std::string& text) {
#ifdef FEMSERVO_HAVE_SYSTEMD
  sd_notify(0, text.c_str());
#else
  (void)text;
#endif
}

}  // namespace

void ServiceNotifier::Observe(int8_t state, const std::string& detail) {
  std::string message;
  if (state == heartbeat_t::STATE_RUNNING && !ready_sent_) {
    message += "READY=1\n";
    ready_sent_ = true;
  }
  if (state == heartbeat_t::STATE_STOPPING) message += "STOPPING=1\n";
  std::string status = StateName(state);
  if (!detail.empty()) status += ": " + detail;
  if (status != last_status_) {
    message += "STATUS=" + status + "\n";
    last_status_ = status;
  }
  message += "WATCHDOG=1";
  Notify(message);
}

}  // namespace femservo

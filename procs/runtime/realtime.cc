#include "procs/runtime/realtime.h"

#include <cerrno>
#include <cstring>

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

namespace femservo {

std::string TryRealtime(int priority, bool lock_memory) {
  std::string refused;
  sched_param param{};
  param.sched_priority = priority;
  if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); rc != 0) {
    refused = std::string("SCHED_FIFO refused (") + std::strerror(rc) + ")";
  }
  if (lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    refused += std::string(refused.empty() ? "" : "; ") + "mlockall refused (" + std::strerror(errno) + ")";
  }
  return refused;
}

}  // namespace femservo

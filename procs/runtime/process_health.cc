#include "procs/runtime/process_health.h"

namespace femservo {

void ProcessHealth::SetDetail(const std::string& detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  detail_ = detail;
}

std::string ProcessHealth::detail() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return detail_;
}

}  // namespace femservo

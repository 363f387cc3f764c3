#pragma once
/// @file
/// Counters every process reports in HEARTBEAT; written by any thread.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

namespace femservo {

struct ProcessHealth {
  std::atomic<int64_t> received{0};   ///< messages accepted
  std::atomic<int64_t> rejected{0};   ///< bad fingerprint, size, value
  std::atomic<int64_t> dropped{0};    ///< valid but not used: stale, out of order, queue full
  std::atomic<int64_t> published{0};
  std::atomic<int8_t> state{0};       ///< heartbeat_t::STATE_*

  void SetDetail(const std::string& detail);
  std::string detail() const;

 private:
  mutable std::mutex mutex_;
  std::string detail_;
};

}  // namespace femservo

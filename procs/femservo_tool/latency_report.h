#pragma once
/// @file
/// `femservo status --latency`: per-channel rates and sizes, and the latency
/// from a camera frame's exposure to the GRIPPER_CMD computed from it
/// (GRIPPER_CMD.header.utime - source_utime, both sender stamps: the
/// FEATURE_POINTS it used carry the frame's exposure time), live or from a log.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace femservo::tool {

class LatencyReport {
 public:
  /// One message seen at `utime` (us: receipt live, the log's timestamp in a log).
  void Add(const std::string& channel, const void* data, size_t size, int64_t utime);
  /// Prints the channel table and the latency line; returns the number of
  /// GRIPPER_CMD latencies measured.
  size_t Print() const;
  /// Latencies measured, ms.
  const std::vector<double>& latencies_ms() const { return latency_ms_; }

 private:
  struct Channel {
    int64_t count = 0;
    int64_t bytes = 0;
    int64_t first = 0, last = 0;
  };
  std::map<std::string, Channel> channels_;
  std::vector<double> latency_ms_;
  int64_t bad_commands_ = 0;
};

/// Reads every event of an LCM log into `report`. Returns "" or why not.
std::string ReadLog(const std::string& path, LatencyReport* report);

}  // namespace femservo::tool

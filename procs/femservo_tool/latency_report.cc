#include "procs/femservo_tool/latency_report.h"

#include <algorithm>
#include <cstdio>

#include <lcm/lcm-cpp.hpp>

#include "femservo/gripper_cmd_t.hpp"
#include "procs/runtime/channels.h"
#include "procs/runtime/wire_schema.h"

namespace femservo::tool {
namespace {

double Quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

void LatencyReport::Add(const std::string& channel, const void* data, size_t size, int64_t utime) {
  Channel& c = channels_[channel];
  if (c.count == 0) c.first = utime;
  c.last = utime;
  ++c.count;
  c.bytes += static_cast<int64_t>(size);
  if (channel != channels::kGripperCmd) return;
  // Decoded only after the wire check, as every process does.
  const wire::TypeSchema* schema = wire::FindTypeByFingerprint(static_cast<uint64_t>(gripper_cmd_t::getHash()));
  gripper_cmd_t cmd;
  if (schema == nullptr || wire::CheckEncoded(*schema, data, size) ||
      cmd.decode(data, 0, static_cast<int>(size)) != static_cast<int>(size)) {
    ++bad_commands_;
    return;
  }
  if (cmd.stop || cmd.source_utime <= 0) return;  // an explicit stop was computed from no frame
  latency_ms_.push_back(1e-3 * static_cast<double>(cmd.header.utime - cmd.source_utime));
}

size_t LatencyReport::Print() const {
  std::printf("%-20s %9s %9s %11s\n", "CHANNEL", "MESSAGES", "RATE_Hz", "MEAN_BYTES");
  for (const auto& [name, c] : channels_) {
    const double span = 1e-6 * static_cast<double>(c.last - c.first);
    const double rate = c.count > 1 && span > 0 ? static_cast<double>(c.count - 1) / span : 0.0;
    std::printf("%-20s %9lld %9.1f %11lld\n", name.c_str(), static_cast<long long>(c.count), rate,
                static_cast<long long>(c.count > 0 ? c.bytes / c.count : 0));
  }
  if (latency_ms_.empty()) {
    std::printf("camera frame -> GRIPPER_CMD: no motion command seen%s\n",
                bad_commands_ > 0 ? " (only malformed ones)" : "");
  } else {
    std::printf("camera frame -> GRIPPER_CMD: median %.1f ms, p99 %.1f ms, max %.1f ms over %zu commands%s\n",
                Quantile(latency_ms_, 0.5), Quantile(latency_ms_, 0.99), Quantile(latency_ms_, 1.0),
                latency_ms_.size(), bad_commands_ > 0 ? " (malformed ones left out)" : "");
  }
  std::fflush(stdout);
  return latency_ms_.size();
}

std::string ReadLog(const std::string& path, LatencyReport* report) {
  lcm::LogFile log(path, "r");
  if (!log.good()) return "cannot open the log " + path;
  for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    report->Add(e->channel, e->data, static_cast<size_t>(e->datalen), e->timestamp);
  }
  return "";
}

}  // namespace femservo::tool

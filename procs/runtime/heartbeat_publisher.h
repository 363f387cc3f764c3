#pragma once
/// @file
/// Publishes HEARTBEAT for a process from its ProcessHealth and loop stats.

#include <string>
#include <thread>

#include "procs/runtime/clock.h"
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/process_health.h"

namespace femservo {

class HeartbeatPublisher {
 public:
  /// Publishes on `node` every `period` s (default 0.5 s = 2 Hz) on its own thread.
  HeartbeatPublisher(LcmNode& node, const Clock& clock, std::string name, double period = 0.5);
  ~HeartbeatPublisher();

  /// Loop whose rate, worst body time and overruns the heartbeat reports.
  void set_loop_stats(LoopStats* stats) { loop_stats_ = stats; }
  void Start();
  /// Publishes one last heartbeat with STATE_STOPPING and joins.
  void Stop();
  /// Publishes one heartbeat now (also used by Start/Stop).
  void PublishNow();

 private:
  LcmNode& node_;
  const Clock& clock_;
  std::string name_;
  std::string host_;
  double period_;
  std::atomic<LoopStats*> loop_stats_{nullptr};
  int64_t seq_ = 0;
  double last_publish_ = 0.0;
  StopToken stop_;
  std::thread thread_;
};

}  // namespace femservo

#pragma once
/// @file
/// Publishes HEARTBEAT for a process from its ProcessHealth and loop stats,
/// and tells systemd the same when it runs under a notify unit.

#include <mutex>
#include <string>
#include <thread>

#include "procs/runtime/clock.h"
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/process_health.h"
#include "procs/runtime/service_notify.h"

namespace femservo {

class HeartbeatPublisher {
 public:
  /// Publishes on `node` every `period` s (default 0.5 s = 2 Hz) on its own thread.
  HeartbeatPublisher(LcmNode& node, const Clock& clock, std::string name, double period = 0.5);
  ~HeartbeatPublisher();

  /// Loop whose rate, worst body time and overruns the heartbeat reports
  /// (nullptr: none). Once it returns, the heartbeat thread no longer reads
  /// the previous stats: clear it before they are destroyed (see Report).
  void set_loop_stats(LoopStats* stats);

  /// Reports `stats` until the returned object is destroyed: declare it
  /// after the loop, so it goes first (the heartbeat thread outlives the loop).
  class Reporting {
   public:
    Reporting(HeartbeatPublisher& hb, LoopStats& stats) : hb_(hb) { hb_.set_loop_stats(&stats); }
    ~Reporting() { hb_.set_loop_stats(nullptr); }
    Reporting(const Reporting&) = delete;
    Reporting& operator=(const Reporting&) = delete;

   private:
    HeartbeatPublisher& hb_;
  };
  [[nodiscard]] Reporting Report(LoopStats& stats) { return Reporting(*this, stats); }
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
  std::mutex stats_mutex_;  // held while the stats are read, and to change them
  LoopStats* loop_stats_ = nullptr;
  ServiceNotifier service_;  // systemd, under a Type=notify unit
  int64_t seq_ = 0;
  double last_publish_ = 0.0;
  StopToken stop_;
  std::thread thread_;
};

}  // namespace femservo

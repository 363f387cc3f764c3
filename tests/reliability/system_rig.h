#pragma once
/// @file
/// The whole simulated system of deploy/sim-one-host.yaml under
/// `femservo launch` on a unique URL (ttl=0), for fault-injection tests: the
/// shipped configs, except that the bridge does not arm itself (as on a real
/// robot), so the test arms it and every re-arm it needs is visible.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "procs/robot_bridge/bridge_process_config.h"
#include "tests/harness/process_harness.h"
#include "tests/reliability/message_ledger.h"
#include "tests/reliability/robot_watch.h"

namespace femservo::testing {

/// The processes of deploy/sim-one-host.yaml, in start order.
const std::vector<std::string>& SimProcesses();

/// A RUNNING heartbeat, or sim_world's degraded one that only says it cannot
/// keep up with its clock (it runs, slower than the clock: not a fault here).
bool IsRunning(const heartbeat_t& h);

class SystemRig {
 public:
  /// Writes the deployment and the bridge config; starts nothing. Add
  /// subscriptions to `test.node` before Launch(). With `time_factor` > 0 the
  /// system runs on simulated time (`femservo launch --time-factor`). With
  /// `realtime` false, the bridge and the controller do not ask for
  /// SCHED_FIFO: they compete with every other process, as for a lab user
  /// without real-time privileges.
  explicit SystemRig(double time_factor = 0.0, bool realtime = true);
  /// Stops the launcher (robot to rest first) and everything it started.
  ~SystemRig();

  /// Starts the test node and `femservo launch`; waits until every process
  /// sent a RUNNING heartbeat (fem_server's means: tracked), then arms the
  /// bridge. Returns "" or what failed.
  std::string Launch(double timeout = 90.0);
  /// BRIDGE_CMD ARM, as `femservo arm` does; true once ROBOT_STATE says armed.
  bool Arm(double timeout = 20.0);
  /// The newest HEARTBEAT of `name`, if any.
  std::optional<heartbeat_t> Latest(const std::string& name);
  /// Waits for a RUNNING heartbeat of `name` from another pid than `old_pid`.
  std::optional<heartbeat_t> WaitRestarted(const std::string& name, int old_pid, double timeout);
  /// Waits until every process has sent a RUNNING heartbeat since the call
  /// (fem_server's means: tracked). "" or which did not, with their state.
  std::string WaitAllRunning(double timeout);
  /// The same for `names`, counting heartbeats from index `from` of
  /// heartbeats.messages() on.
  std::string WaitRunning(const std::vector<std::string>& names, size_t from, double timeout);
  /// `femservo task`: feature 1 moved by (0, dy, 0) m in C from where it is,
  /// followed up to `wait` s (the tool exits 0 when the task is done).
  std::unique_ptr<TestProcess> StartTask(double dy, double wait);
  /// The robot's mode and fault and each process's newest HEARTBEAT state
  /// and detail, for failure messages.
  std::string Describe();
  /// The launcher's output so far (restarts, exits).
  std::string launcher_output() const { return launcher_ ? launcher_->output() : ""; }
  const std::string& url() const { return url_; }
  const TempDir& dir() const { return dir_; }

 private:
  std::string url_;
  double time_factor_;
  TempDir dir_;
  std::string deploy_path_;

 public:
  /// The bridge's config as deployed (the shipped file, auto_arm off).
  BridgeProcessConfig bridge_config;
  TestNode test;
  Collector<heartbeat_t> heartbeats;
  /// Every ROBOT_STATE checked against bridge_config's limits.
  RobotWatch robot;
  /// Every message on the URL, for comparison with a recorded log.
  MessageLedger ledger;

 private:
  std::unique_ptr<TestProcess> launcher_;
};

}  // namespace femservo::testing

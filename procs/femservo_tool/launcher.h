#pragma once
/// @file
/// Starts one host's processes of a deployment in order, watches them through
/// HEARTBEAT and waitpid, restarts a crashed one with backoff, and stops
/// everything cleanly — the robot first.

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "femservo/heartbeat_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "procs/femservo_tool/deployment.h"
#include "procs/femservo_tool/sim_time_launch.h"
#include "procs/runtime/lcm_node.h"

namespace femservo::tool {

/// Finds a process binary: beside the femservo executable, in the build
/// tree's procs/<name>/ folder next to it, then on PATH. "" when not found.
std::string FindProcessBinary(const std::string& binary);

class Launcher {
 public:
  /// With `sim` enabled, a `femservo simclock` process (sim_clock) starts
  /// first and stops last, and every process gets --sim-clock (the caller
  /// checks the deployment first: CheckSimTimeDeployment).
  Launcher(const Deployment& deployment, const std::string& host, bool show_table, const SimTime& sim = {});
  ~Launcher();

  /// Starts every process in order, each after the previous one's first
  /// RUNNING heartbeat. Throws std::runtime_error naming the process that
  /// would not start (everything started so far is stopped first).
  void StartAll();
  /// Watches until SIGINT/SIGTERM or `duration` s (> 0); restarts crashed
  /// processes. Returns the number of processes that failed for good.
  int Supervise(double duration);
  /// Robot to rest (BRIDGE_CMD STOP, then DISARM, confirmed from ROBOT_STATE),
  /// then SIGTERM in reverse start order, SIGKILL after a grace period.
  void StopAll();

 private:
  struct Child {
    const ProcessSpec* spec = nullptr;
    int pid = -1;
    int restarts = 0;
    double next_restart = 0.0;  // monotonic s, when crashed
    bool failed = false;
    std::string last_exit;
  };
  int Spawn(const ProcessSpec& spec);
  bool WaitRunning(const std::string& name, double timeout);
  void PrintTable();
  void RobotToRest();

  Deployment deployment_;
  std::string host_;
  bool show_table_;
  SimTime sim_;
  ProcessHealth health_;
  LcmNode node_;
  std::mutex mutex_;
  std::map<std::string, std::pair<heartbeat_t, double>> heartbeats_;  // name -> (last, monotonic s)
  robot_state_t robot_{};
  double robot_seen_ = -1.0;
  std::vector<Child> children_;
};

}  // namespace femservo::tool

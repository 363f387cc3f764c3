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
#include "procs/femservo_tool/child_console.h"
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
  /// checks the deployment first: CheckSimTimeDeployment). Each child writes
  /// to `log_dir`/<name>.log (created); the console shows those lines.
  /// The deployment's key_file (or its unauthenticated) goes to every child.
  Launcher(const Deployment& deployment, const std::string& host, bool show_table, const std::string& log_dir,
           const SimTime& sim = {});
  ~Launcher();

  /// Starts every process in order, each after the previous one's first
  /// RUNNING heartbeat. Throws std::runtime_error naming the process that
  /// would not start, with the end of its own output (everything started so
  /// far is stopped first). A child that exits is noticed within 20 ms.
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
  /// "" once `c` sent a RUNNING heartbeat; otherwise why it did not.
  std::string WaitRunning(Child& c, double timeout);
  std::string LogFile(const ProcessSpec& spec) const;
  /// Prints to the terminal (if it is still there) and to <log_dir>/launch.log.
  void Say(const char* format, ...) __attribute__((format(printf, 2, 3)));
  void Write(const std::string& text, bool to_log);
  void PrintTable();
  void RobotToRest();

  Deployment deployment_;
  std::string host_;
  bool show_table_;
  SimTime sim_;
  std::string log_dir_;
  std::FILE* log_ = nullptr;  // <log_dir>/launch.log
  ChildConsole console_;
  ProcessHealth health_;
  LcmNode node_;
  std::mutex mutex_;
  std::map<std::string, std::pair<heartbeat_t, double>> heartbeats_;  // name -> (last, monotonic s)
  robot_state_t robot_{};
  double robot_seen_ = -1.0;
  std::vector<Child> children_;
};

}  // namespace femservo::tool

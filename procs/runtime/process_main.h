#pragma once
/// @file
/// The one way every femservo process starts, runs and stops.
///
///   int main(int argc, char** argv) {
///     return femservo::RunProcess(argc, argv, "controller", AddOptions, DoMain);
///   }
///
/// RunProcess parses the common options (--config, --lcm-url, --name,
/// --sim-clock, --log-level, --key-file, --unauthenticated), sets up logging, the clock, the LCM node and
/// HEARTBEAT, turns SIGINT/SIGTERM into a stop request that wakes every loop,
/// and maps errors to exit codes: 0 done, 1 runtime error, 2 bad config or
/// command line. A second SIGINT/SIGTERM exits at once.

#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "procs/runtime/clock.h"
#include "procs/runtime/heartbeat_publisher.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/process_health.h"
#include "procs/runtime/stop_token.h"

namespace femservo {

struct ProcessArgs {
  std::string config_path;  ///< --config: the process's YAML file ("" = defaults)
  std::string lcm_url;      ///< resolved: --lcm-url, else $LCM_DEFAULT_URL, else the default
  std::string name;         ///< --name: name in HEARTBEAT (default: the process kind)
  bool use_sim_clock = false;  ///< --sim-clock: time from SIM_CLOCK instead of the wall clock
  std::string log_level = "info";
  /// --key-file: the GRIPPER_CMD key (overrides the config's key_file). Read
  /// by the processes that send or receive GRIPPER_CMD (controller,
  /// robot_bridge); the others ignore it, so a launcher can pass it to all.
  std::string key_file;
  /// --unauthenticated: commands are neither signed nor checked (an explicit
  /// choice, from a deployment's `unauthenticated: true`; docs/SECURITY.md).
  /// robot_bridge refuses it with a real backend.
  bool unauthenticated = false;
};

/// What a process's DoMain gets.
struct ProcessContext {
  ProcessArgs args;
  StopToken& stop;
  ProcessHealth& health;
  Clock& clock;
  LcmNode& node;
  HeartbeatPublisher& heartbeat;
  /// With --sim-clock, the clock as a SimClock (its time factor, WaitFor);
  /// nullptr on the wall clock.
  SimClock* sim_clock = nullptr;
};

/// Runs a process. `add_options` may add process-specific options to the
/// command line before parsing; `body` runs until it returns or until stop.
int RunProcess(int argc, char** argv, const std::string& kind,
               const std::function<void(CLI::App&)>& add_options,
               const std::function<int(ProcessContext&)>& body);

}  // namespace femservo

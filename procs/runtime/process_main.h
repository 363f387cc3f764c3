#pragma once
/// @file
/// The one way every femservo process starts, runs and stops.
///
///   int main(int argc, char** argv) {
///     return femservo::RunProcess<ControllerConfig>(argc, argv, "controller", nullptr,
///         [](const ControllerConfig& c, ProcessContext& ctx) { return std::make_unique<ControllerProcess>(c, ctx); });
///   }
///
/// RunProcess parses the common options (--config, --lcm-url, --image-lcm-url, --name,
/// --sim-clock, --log-level, --key-file, --unauthenticated, --print-config,
/// --version), sets up logging, the clock, the LCM node and
/// HEARTBEAT, turns SIGINT/SIGTERM into a stop request that wakes every loop,
/// and maps errors to exit codes: 0 done, 1 runtime error, 2 bad config or
/// command line. A second SIGINT/SIGTERM exits at once.

#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "procs/runtime/clock.h"
#include "procs/runtime/config_archive.h"
#include "procs/runtime/heartbeat_publisher.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/process_health.h"
#include "procs/runtime/process_parts.h"
#include "procs/runtime/stop_token.h"

namespace femservo {

struct ProcessArgs {
  std::string config_path;  ///< --config: the process's YAML file ("" = defaults)
  std::string lcm_url;      ///< resolved: --lcm-url, else $LCM_DEFAULT_URL, else the default
  /// Image channels (CAMERA_RGBD): --image-lcm-url, else ImageLcmUrl(lcm_url)
  /// (the next port, ttl=0: images stay on this host).
  std::string image_lcm_url;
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

/// What a process's parts get.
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

/// Makes a process's parts (process_parts.h) once the node is up.
using PartsMaker = std::function<std::unique_ptr<ProcessParts>(ProcessContext&)>;

/// What RunProcess needs of a process's config: to load it (before any
/// network is touched: a bad config exits 2 at once) into a PartsMaker, and
/// to print it for --print-config (the effective config as YAML that
/// --config reads back unchanged).
struct ConfigHooks {
  std::function<PartsMaker(const std::string& config_path)> load;
  std::function<std::string(const std::string& config_path)> print;
};

/// Runs a process (see process_parts.h for the order it owns).
/// `add_options` may add process-specific options before parsing.
int RunProcess(int argc, char** argv, const std::string& kind, const std::function<void(CLI::App&)>& add_options,
               const ConfigHooks& config);

/// The same for a process whose config is `Config` (config_archive.h):
/// `make` builds the parts from the loaded config.
template <class Config>
int RunProcess(int argc, char** argv, const std::string& kind, const std::function<void(CLI::App&)>& add_options,
               std::function<std::unique_ptr<ProcessParts>(const Config&, ProcessContext&)> make) {
  ConfigHooks hooks;
  hooks.load = [make](const std::string& path) -> PartsMaker {
    auto config = std::make_shared<const Config>(LoadConfig<Config>(path));
    return [make, config](ProcessContext& ctx) { return make(*config, ctx); };
  };
  hooks.print = [kind](const std::string& path) {
    return PrintConfig(LoadConfig<Config>(path),
                       "femservo_" + kind + " config" + (path.empty() ? " (defaults)" : " from " + path));
  };
  return RunProcess(argc, argv, kind, add_options, hooks);
}

}  // namespace femservo

#pragma once
/// @file
/// A deployment file: the processes of a femservo system, their config files,
/// the host of each, and the LCM URL.
///
///   name: sim-one-host
///   lcm_url: "udpm://239.255.76.67:7667?ttl=0"
///   key_file: /etc/femservo/command.key   # optional on one host (default: the host key); required across hosts
///   unauthenticated: false                 # true: no command is signed or checked (simulation only)
///   restart: {max_restarts: 5, backoff_initial: 0.5, backoff_max: 10}
///   processes:
///     - name: robot_bridge                 # unique; the name in HEARTBEAT
///       binary: femservo_robot_bridge      # found beside `femservo`, in the build tree, or on PATH
///       config: ../config/robot_bridge.yaml   # relative to this file
///       host: localhost                    # which launcher starts it (--host)
///       args: ["--sim-clock"]
///       start_timeout: 20                  # s to wait for its first RUNNING heartbeat
///       restart: true

#include <string>
#include <vector>

#include "procs/runtime/config.h"

namespace femservo::tool {

struct ProcessSpec {
  std::string name;
  std::string binary;
  std::string config;        ///< absolute after loading ("" = defaults)
  std::string host = "localhost";
  std::vector<std::string> args;
  double start_timeout = 20.0;
  bool restart = true;
  void Read(ConfigNode& n);
};

struct RestartPolicy {
  int max_restarts = 5;        ///< per process, then it is left stopped and reported
  double backoff_initial = 0.5;  ///< s before the first restart, doubled each time
  double backoff_max = 10.0;   ///< s
};

struct Deployment {
  std::string name;
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  /// GRIPPER_CMD key file (command_key.h; relative to this file), passed to
  /// every process as --key-file (the controller signs, robot_bridge checks).
  /// Multi-host deployments must name one.
  std::string key_file;
  /// No command is signed or checked: every process gets --unauthenticated.
  /// A choice for simulations on one host; robot_bridge refuses it with a
  /// real backend, and a deployment across hosts cannot make it.
  bool unauthenticated = false;
  RestartPolicy restart;
  std::vector<ProcessSpec> processes;
  std::string path;            ///< the file it was read from

  void Read(ConfigNode& n);
  void Validate() const;
  /// The processes of `host` ("" = all), in start order.
  std::vector<const ProcessSpec*> ForHost(const std::string& host) const;
  /// All hosts named, in order of first appearance.
  std::vector<std::string> Hosts() const;
};

/// Loads and validates a deployment file; relative config paths are resolved
/// against its folder. Throws ConfigError naming the file and key.
Deployment LoadDeployment(const std::string& path);

}  // namespace femservo::tool

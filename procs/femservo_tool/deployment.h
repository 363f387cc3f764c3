#pragma once
/// @file
/// A deployment file: the processes of a femservo system, their config files,
/// the host of each, and the LCM URL.
///
///   name: sim-one-host
///   lcm_url: "udpm://239.255.76.67:7667?ttl=0"
///   image_lcm_url: ""                      # CAMERA_RGBD ("": the next port, ttl=0, on the camera's host only)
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

#include "common/name_value.h"
#include "procs/runtime/config_archive.h"

namespace femservo::tool {

struct ProcessSpec {
  std::string name;
  std::string binary;
  std::string config;        ///< absolute after loading ("" = defaults)
  std::string host = "localhost";
  std::vector<std::string> args;
  double start_timeout = 20.0;
  bool restart = true;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(name).Doc("unique; the name in HEARTBEAT").Required().NonEmpty());
    a->Visit(FEMSERVO_NVP(binary).Doc("found beside femservo, in the build tree, or on PATH").Required().NonEmpty());
    a->Visit(FEMSERVO_NVP(config).Doc("relative to the deployment file (\"\": defaults)"));
    a->Visit(FEMSERVO_NVP(host).Doc("which launcher starts it (--host)").NonEmpty());
    a->Visit(FEMSERVO_NVP(args).Doc("more command-line arguments"));
    a->Visit(FEMSERVO_NVP(start_timeout).Doc("s to wait for its first RUNNING heartbeat").Range(0.1, 600.0));
    a->Visit(FEMSERVO_NVP(restart).Doc("restarted when it dies"));
  }
};

struct RestartPolicy {
  int max_restarts = 5;        ///< per process, then it is left stopped and reported
  double backoff_initial = 0.5;  ///< s before the first restart, doubled each time
  double backoff_max = 10.0;   ///< s

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(max_restarts).Doc("per process, then it is left stopped and reported").Range(0, 1000));
    a->Visit(FEMSERVO_NVP(backoff_initial).Doc("s before the first restart, doubled each time").Range(0.0, 600.0));
    a->Visit(FEMSERVO_NVP(backoff_max).Doc("s").Range(backoff_initial, 3600.0));
  }
};

struct Deployment {
  std::string name;
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  /// CAMERA_RGBD's URL, passed to every process as --image-lcm-url; "" =
  /// derived from lcm_url with ttl=0, so raw images never leave the camera's
  /// host. Needed (with ttl >= 1) only when an image reader runs elsewhere.
  std::string image_lcm_url;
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
  std::string path;  ///< the file it was read from; not a key

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(name).Required().NonEmpty());
    a->Visit(FEMSERVO_NVP(lcm_url).Doc("ttl=0 keeps traffic on one host"));
    a->Visit(FEMSERVO_NVP(image_lcm_url)
                 .Doc("CAMERA_RGBD (\"\": the next port with ttl=0: images stay on the camera's host)"));
    a->Visit(FEMSERVO_NVP(key_file).Doc("command key, relative to this file; required across hosts"));
    a->Visit(FEMSERVO_NVP(unauthenticated).Doc("no command signed or checked (simulation on one host only)"));
    a->Visit(FEMSERVO_NVP(restart).Doc("the restart policy"));
    a->Visit(FEMSERVO_NVP(processes).Doc("in start order").NonEmpty());
    a->Check(FirstRepeatedName().empty(), "processes", "the name '" + FirstRepeatedName() + "' is used twice");
  }
  /// Throws ConfigError for what only the whole deployment shows: hosts
  /// against the URL's ttl and the key, config files that do not exist, a
  /// simulated camera with nothing to render (no sim_world), images read on
  /// another host than the camera's without an image URL that reaches it,
  /// a controller whose workspace is not the bridge's.
  void CheckConsistent() const;
  /// The camera part of CheckConsistent.
  void CheckCamera() const;
  /// The workspace part: the controller's box is the bridge's (it keeps the
  /// gripper inside what the bridge allows; a smaller one would fail tasks the
  /// bridge allows, a larger one push into the bridge's clamp unawares).
  void CheckWorkspace() const;
  /// The first process name used twice, or "".
  std::string FirstRepeatedName() const;
  /// The processes of `host` ("" = all), in start order.
  std::vector<const ProcessSpec*> ForHost(const std::string& host) const;
  /// All hosts named, in order of first appearance.
  std::vector<std::string> Hosts() const;
};

/// Whether `p` runs the process of this kind ("robot_bridge" runs
/// femservo_robot_bridge, wherever the binary is).
bool IsKind(const ProcessSpec& p, const std::string& kind);

/// The `backend` key of a robot_bridge's or camera_capture's config file
/// ("sim", their default, when the file has none or there is no file).
/// Throws ConfigError for a file that cannot be read.
std::string ConfiguredBackend(const ProcessSpec& p);

/// Loads and validates a deployment file; relative config paths are resolved
/// against its folder. Throws ConfigError naming the file and key.
Deployment LoadDeployment(const std::string& path);

}  // namespace femservo::tool

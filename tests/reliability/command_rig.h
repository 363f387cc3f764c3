#pragma once
/// @file
/// What the command-authority process tests share: key files, a real
/// robot_bridge on its own URL (optionally with a key_file), arming it, and
/// checks on the ROBOT_STATE it published.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "femservo/gripper_cmd_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/runtime/command_key.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {

/// A new random key file `name` in `dir`, chmod'ed to `mode`. Returns its path.
std::string WriteKeyFile(const TempDir& dir, const std::string& name, unsigned mode = 0600);

/// A motion command (0.02 m/s along x_C) of `session`, dated now, unsigned.
gripper_cmd_t MotionCmd(int64_t session, int64_t seq);

/// FakeServoInputs::StartTask() signed with the key in `key_file` (the controller's), dated now.
task_t TaskSignedWith(const std::string& key_file);

/// True when no ROBOT_STATE shows a joint velocity command or RUNNING.
bool NeverMoved(const std::vector<robot_state_t>& states);

/// The largest |dq_cmd| of a state, rad/s.
double MaxDqCmd(const robot_state_t& s);

struct BridgeRig {
  /// Starts femservo_robot_bridge (ROBOT_STATE at `state_rate`, watching
  /// the HEARTBEAT of "controller") with `key_file` ("" = the host key, as
  /// by default).
  explicit BridgeRig(const std::string& key_file, double state_rate = 500.0);
  /// BRIDGE_CMD ARM signed with the rig's key; the session from ROBOT_STATE,
  /// 0 when it did not arm within 20 s.
  int64_t Arm();
  /// The latest HEARTBEAT of robot_bridge (waits up to 10 s for one after now).
  heartbeat_t Heartbeat();
  /// A real controller on this rig's URL with `key_file` ("" = none).
  std::unique_ptr<TestProcess> StartController(const std::string& key_file);

  TempDir dir;
  std::optional<CommandKey> key;  ///< the key the bridge checks
  std::string url;
  TestNode test;
  Collector<robot_state_t> states;
  Collector<heartbeat_t> heartbeats;
  std::unique_ptr<TestProcess> bridge;
};

}  // namespace femservo::testing

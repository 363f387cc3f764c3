#pragma once
/// @file
/// Arming a running robot_bridge from a process test, as `femservo arm` does.

#include <string>

#include "femservo/bridge_cmd_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "procs/runtime/command_key.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {

/// A BRIDGE_CMD ARM answering the challenge `nonce` (a ROBOT_STATE's
/// arm_nonce), naming `controller`, dated now and signed with `key`.
bridge_cmd_t SignedArm(const CommandKey& key, int64_t nonce, const std::string& controller = "controller");

/// Publishes an ARM signed with `key` (nullptr: the host key) answering the
/// newest ROBOT_STATE's challenge and waits (up to `timeout` s) for a
/// ROBOT_STATE in MODE_ARMED with a new session; returns it, 0 on timeout.
int64_t ArmBridge(LcmNode& node, Collector<robot_state_t>& states, const std::string& controller,
                  double timeout = 20.0, const CommandKey* key = nullptr);

}  // namespace femservo::testing

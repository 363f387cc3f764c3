#pragma once
/// @file
/// Arming a running robot_bridge from a process test, as `femservo arm` does.

#include <string>

#include "femservo/robot_state_t.hpp"
#include "tests/harness/process_harness.h"

namespace femservo::testing {

/// Publishes BRIDGE_CMD ARM naming `controller` and waits (up to `timeout`
/// s) for a ROBOT_STATE in MODE_ARMED; returns its session, 0 on timeout.
int64_t ArmBridge(LcmNode& node, Collector<robot_state_t>& states, const std::string& controller,
                  double timeout = 20.0);

}  // namespace femservo::testing

#pragma once
/// @file
/// The robot_bridge's edge: GRIPPER_CMD in (the core's command), ROBOT_STATE
/// out (the core's output). Authentication (the MAC) and the node's own
/// fields (loop timing, arm nonce, header) stay with the node.

#include "femservo/gripper_cmd_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "robot_bridge/bridge_core.h"
#include "robot_bridge/command_gate.h"

namespace femservo {

/// The core's command of a GRIPPER_CMD. Everything the CommandGate judges
/// (session, seq, age, twist frame, finite values) is passed through as sent.
bridge::GripperCommand GripperCommandFromMessage(const gripper_cmd_t& m);

/// Fills the core's part of ROBOT_STATE from one tick: joints, commanded
/// velocities, X_BG, X_CG, the twist, mode, fault reason, session and the
/// command's bookkeeping. Header, loop timing and the arm authority's fields
/// are the node's.
void RobotStateToMessage(const bridge::BridgeOutput& out, const bridge::JointMeasurement& measured, robot_state_t* m);

}  // namespace femservo

#pragma once
/// @file
/// Translators between the controller's messages and the control core's
/// structs, and the semantic checks of those messages (sizes consistent,
/// frames right, values in range). The wire check (fingerprint, lengths,
/// finite numbers) has already run in LcmNode.

#include "controller/servo_inputs.h"
#include "controller/task_sequencer.h"
#include "femservo/deformation_model_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/runtime/lcm_node.h"
#include "procs/translators/message_checks.h"

namespace femservo {

ValidationResult CheckTask(const task_t& m);

/// Fills `out` (reusing its storage) from a validated message.
void FeatureMeasurementFromMessage(const feature_points_t& m, double received, control::FeatureMeasurement* out);
void ModelSnapshotFromMessage(const deformation_model_t& m, double received, control::ModelSnapshot* out);
/// The gripper in B and the camera's axes in B (X_BC = X_BG X_CG^-1) of a
/// ROBOT_STATE that CheckRobotState passed.
control::RobotPose RobotPoseFromMessage(const robot_state_t& m, double received);
/// The task of an ACTION_START message.
control::TaskSpec TaskSpecFromMessage(const task_t& m);

}  // namespace femservo

#pragma once
/// @file
/// A cloud moved with the gripper from its frame's exposure to the model step.

#include "procs/fem_server/pose_history.h"
#include "procs/fem_server/tracked_model.h"

namespace femservo {

/// *out = `cloud` moved rigidly by X_CG_now X_CG(cloud.utime)^-1, the
/// gripper's motion since the exposure (poses from `history`); unmoved when
/// the history does not cover that time. Reuses out's buffer.
void MoveCloudWithGripper(const CloudSample& cloud, const PoseHistory& history, const Eigen::Isometry3d& X_CG_now,
                          CloudSample* out);

}  // namespace femservo

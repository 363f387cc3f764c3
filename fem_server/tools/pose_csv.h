#pragma once
/// @file
/// Gripper trajectories as CSV files of timed poses.

#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace femservo::fem {

/// Pose X_WG of the gripper at time t (s).
struct TimedPose {
  double t = 0.0;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
};

/// Reads "t,x,y,z,qw,qx,qy,qz" rows (s, m, unit quaternion; a first line
/// that does not start with a number is a header; '#' lines are comments).
/// Throws std::runtime_error naming the file and line for a missing file, a
/// row without 8 numbers, non-increasing times or a quaternion of norm far
/// from 1 (> 1e-3 off; it is normalised otherwise), and for fewer than 2 rows.
std::vector<TimedPose> ReadPoseCsv(const std::string& path);

/// Pose at time t: linear interpolation of the position and slerp of the
/// rotation between the bracketing rows; clamped to the first/last pose.
Eigen::Isometry3d InterpolatePose(const std::vector<TimedPose>& poses, double t);

}  // namespace femservo::fem

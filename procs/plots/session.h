#pragma once
/// @file
/// A servo session as the plots see it, whatever it came from (a recorded
/// LCM log through femservo plot, or the closed-loop simulator's trace):
/// the error of each feature against its target, the gripper twist, and the
/// features' 3D trajectories with their targets. Frame C, SI units.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/eigen_types.h"

namespace femservo::plots {

/// One feature's error at one controller cycle.
struct ErrorSample {
  double t = 0.0;         ///< s from the session's start
  int64_t log_utime = 0;  ///< µs, the log's timestamp of the message (0 when not from a log)
  int64_t task_id = 0;    ///< a change of task breaks the plotted line
  int feature_id = 0;
  Eigen::Vector3d e_C = Eigen::Vector3d::Zero();  ///< m, x_f - x_f^* (NaN: unknown)
};

/// The commanded gripper twist at one controller cycle.
struct TwistSample {
  double t = 0.0;                     ///< s from the session's start
  int64_t log_utime = 0;              ///< µs (0 when not from a log)
  Vector6d V_G_C = Vector6d::Zero();  ///< v (m/s), w (rad/s), in C
};

/// One feature's positions over the session and its targets.
struct Trajectory {
  int feature_id = 0;
  std::vector<Eigen::Vector3d> p_C;        ///< m, in time order: front() is the start, back() the end
  std::vector<Eigen::Vector3d> targets_C;  ///< m, every distinct target it was given, in order
};

struct Session {
  std::string title;             ///< e.g. the log's file name or the scenario
  std::string positions_from;    ///< what p_C is: "measured (FEATURE_POINTS)", "true markers"
  std::vector<int> feature_ids;  ///< in order of first appearance
  std::vector<ErrorSample> errors;
  std::vector<TwistSample> twists;
  std::vector<Trajectory> trajectories;
};

}  // namespace femservo::plots

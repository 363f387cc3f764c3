#pragma once
/// @file
/// The gripper's workspace as the controller sees it: the twist never pushes
/// out of the box (the component into a face it sits at is removed, so the
/// gripper slides along the face), and a task whose error stops shrinking
/// while the gripper is held at a face is unreachable.

#include <Eigen/Geometry>

#include "common/name_value.h"

namespace femservo::control {

struct WorkspaceLimits {
  bool enabled = true;
  Eigen::Vector3d min{0.2, -0.6, 0.05};  ///< m, G's box in B (robot_bridge's workspace)
  Eigen::Vector3d max{0.8, 0.6, 0.8};
  double margin = 0.003;           ///< m inside a face where the gripper counts as at it
  double unreachable_after = 1.0;  ///< s at a face without progress: unreachable
  double progress = 0.001;         ///< m the error must shrink by to count as progress

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(enabled).Doc("keep the twist inside the box (needs ROBOT_STATE)"));
    a->Visit(FEMSERVO_NVP(min).Doc("m, corner of G's box in B: robot_bridge's workspace.min").Range(-2.0, 2.0));
    a->Visit(FEMSERVO_NVP(max).Doc("m, the opposite corner: robot_bridge's workspace.max").Range(-2.0, 2.0));
    a->Check((min.array() < max.array()).all(), "max", "must be above min on every axis");
    a->Visit(FEMSERVO_NVP(margin).Doc("m inside a face that counts as at it").Range(0.0, 0.05));
    a->Visit(FEMSERVO_NVP(unreachable_after).Doc("s held at a face with no progress: unreachable").Range(0.05, 60.0));
    a->Visit(FEMSERVO_NVP(progress).Doc("m the error must shrink by to be progress").Range(1e-5, 0.05));
  }
};

class WorkspaceGuard {
 public:
  explicit WorkspaceGuard(const WorkspaceLimits& limits) : limits_(limits) {}

  void Reset();
  /// Removes from V_G_C's linear part (m/s, in C) what pushes G (at p_BG)
  /// out through a face it is within `margin` of; X_BC turns C into B.
  /// Returns the speed removed (m/s).
  double Limit(const Eigen::Isometry3d& X_BC, const Eigen::Vector3d& p_BG, Eigen::Matrix<double, 6, 1>* V_G_C) const;
  /// One cycle's verdict: true when the gripper has been held at a face
  /// (`held`: Limit removed speed) for unreachable_after with the error
  /// (m) not shrinking by `progress`.
  bool Stuck(double now, bool held, double error);
  /// Which face (e.g. "x max") the last Limit held the gripper at.
  const char* face() const { return face_; }

 private:
  WorkspaceLimits limits_;
  double held_since_ = -1.0;
  double best_error_ = 0.0;
  mutable const char* face_ = "";
};

}  // namespace femservo::control

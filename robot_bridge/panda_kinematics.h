#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robot_bridge/panda_limits.h"

namespace femservo {
namespace bridge {

using Matrix67d = Eigen::Matrix<double, 6, 7>;

/// Forward kinematics and geometric Jacobian of a Franka Panda with a Franka
/// Hand, for the gripper centre G.
///
/// Frames: B robot base (Franka's "O"), F flange (Franka's "F", after the
/// flange offset d = 0.107 m), E hand TCP (Franka's nominal "NE" with the
/// Hand: X_FE = translation (0, 0, 0.1034) m then Rz(-pi/4)), G gripper
/// centre, X_EG configurable (identity by default: G = the hand TCP).
///
/// Joint transforms follow Franka's published modified (Craig) DH table:
///   X_{i-1,i} = Rx(alpha_i) Tx(a_i) Rz(theta_i = q_i) Tz(d_i).
///
/// Twists and Jacobian rows are ordered [v; w]: v (m/s) the velocity of the
/// point G, w (rad/s) the angular velocity, both expressed in B — as on the
/// wire (gripper_cmd_t.v, .w) and in libfranka's zeroJacobian.
///
/// Allocates nothing; safe to call from the 1 kHz tick.
class PandaKinematics {
 public:
  /// @param X_EG pose of the gripper centre G in the hand TCP frame E.
  explicit PandaKinematics(const Eigen::Isometry3d& X_EG = Eigen::Isometry3d::Identity());

  /// The fixed hand offset X_FE (0.1034 m along z_F, then Rz(-pi/4)).
  static Eigen::Isometry3d X_FE();

  const Eigen::Isometry3d& X_FG() const { return X_FG_; }

  /// Pose of the flange F in B.
  Eigen::Isometry3d CalcX_BF(const Eigen::Ref<const Vector7d>& q) const;

  /// Pose of the gripper centre G in B.
  Eigen::Isometry3d CalcX_BG(const Eigen::Ref<const Vector7d>& q) const;

  /// Pose of G in B and the 6x7 geometric Jacobian J_BG_B of point G:
  /// [v_BG_B; w_BG_B] = J * dq.
  void CalcPoseAndJacobian(const Eigen::Ref<const Vector7d>& q, Eigen::Isometry3d* X_BG,
                           Matrix67d* J_BG_B) const;

 private:
  // Fills the joint frames X_BJi (i = 1..7) and returns X_BF.
  Eigen::Isometry3d CalcJointFrames(const Eigen::Ref<const Vector7d>& q,
                                    Eigen::Isometry3d X_BJ[7]) const;

  Eigen::Isometry3d X_FG_;
};

/// One modified-DH transform Rx(alpha) Tx(a) Rz(theta) Tz(d).
Eigen::Isometry3d ModifiedDhTransform(double a, double d, double alpha, double theta);

}  // namespace bridge
}  // namespace femservo

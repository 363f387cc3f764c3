#pragma once
/// @file
/// Rigid motion of the gripper and of the manipulated nodes attached to it
/// (paper eq. 23-24).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace femservo::fem {

/// Motion of the gripper over one step: its pose at t + h and its twist
/// V_WG = (v_G, omega_G) in W (linear velocity of the origin of G, then
/// angular velocity), m/s and rad/s. The manipulated nodes get velocity
/// v_G + omega_G x (x_P - x_G) (eq. 23, at x^t) and position X_WG_next p_GP.
struct GripperMotion {
  Eigen::Isometry3d X_WG_next = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 1> V_WG = Eigen::Matrix<double, 6, 1>::Zero();
};

/// The pose reached from X_WG by holding the twist V_WG (in W) for h seconds:
/// p += h v, R <- exp(h [omega]x) R. Precondition: h >= 0.
GripperMotion IntegrateTwist(const Eigen::Isometry3d& X_WG, const Eigen::Matrix<double, 6, 1>& V_WG,
                             double h);

/// The constant twist (in W) that takes X_WG0 to X_WG1 in h seconds (inverse
/// of IntegrateTwist). Precondition: h > 0.
Eigen::Matrix<double, 6, 1> TwistBetween(const Eigen::Isometry3d& X_WG0, const Eigen::Isometry3d& X_WG1,
                                         double h);

/// Skew-symmetric matrix [u]x with [u]x w = u x w.
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& u) {
  Eigen::Matrix3d s;
  s << 0.0, -u.z(), u.y(), u.z(), 0.0, -u.x(), -u.y(), u.x(), 0.0;
  return s;
}

}  // namespace femservo::fem

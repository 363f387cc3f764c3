#pragma once
/// @file
/// The one check that a 4x4 homogeneous matrix is a rigid transform (a pose
/// X_AB), with one tolerance, for configs, messages and files alike.

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/LU>  // determinant()

namespace femservo {

/// Largest deviation from orthonormality of R (max_ij |R^T R - I|) and of the
/// last row from [0 0 0 1] accepted in a rigid transform. Poses on the wire and
/// in configs are doubles from a rotation computed in double precision
/// (errors ~1e-15), or numbers written with at least 7 significant digits.
inline constexpr double kRigidTransformTolerance = 1e-6;

/// Why `X` is not a rigid transform (a proper rotation R = X(0:3, 0:3) and a
/// translation, last row [0 0 0 1], all within kRigidTransformTolerance, every
/// entry finite), or std::nullopt when it is one. The text names the defect
/// and its size, e.g. "|R^T R - I| = 0.5 (tolerance 1e-06)".
inline std::optional<std::string> RigidTransformDefect(const Eigen::Matrix4d& X) {
  if (!X.allFinite()) return std::string("an entry is not finite");
  char text[120];
  const double row_error = (X.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff();
  if (row_error > kRigidTransformTolerance) {
    std::snprintf(text, sizeof(text), "last row is not [0 0 0 1] (off by %.3g, tolerance %.0e)", row_error,
                  kRigidTransformTolerance);
    return std::string(text);
  }
  const Eigen::Matrix3d R = X.topLeftCorner<3, 3>();
  const double orthonormal_error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormal_error > kRigidTransformTolerance) {
    std::snprintf(text, sizeof(text), "|R^T R - I| = %.3g (tolerance %.0e)", orthonormal_error,
                  kRigidTransformTolerance);
    return std::string(text);
  }
  // Orthonormal within the tolerance: det(R) is +-1, and -1 is a reflection.
  if (R.determinant() < 0.0) return std::string("det(R) = -1: a reflection, not a rotation");
  return std::nullopt;
}

}  // namespace femservo

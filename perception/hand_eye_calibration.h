#pragma once
/// @file
/// Eye-to-hand calibration: a static camera C watches a tag T fixed to the
/// gripper G; from pairs (X_BG_i from the robot, X_CT_i from the camera)
/// find the camera pose in the robot base, X_BC.
///
/// Every pair satisfies X_BG_i X_GT = X_BC X_CT_i with X_GT and X_BC
/// constant, i.e. X_GB_i X_BC X_CT_i = X_GT. This is ViSP's eye-in-hand
/// problem rMe_i eMc cMo_i = rMo with rMe_i = X_GB_i = X_BG_i^-1,
/// eMc = X_BC, cMo_i = X_CT_i and rMo = X_GT, which
/// vpHandEyeCalibration::calibrate solves (Tsai rotation, linear
/// translation, then a virtual visual servoing refinement).

#include <vector>

#include <Eigen/Geometry>

namespace femservo::perception {

struct HandEyeResult {
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();  ///< camera in base
  Eigen::Isometry3d X_GT = Eigen::Isometry3d::Identity();  ///< tag in gripper (mean over the pairs)
  double residual_translation_rms = 0.0;  ///< m, spread of X_GB_i X_BC X_CT_i about X_GT
  double residual_rotation_rms = 0.0;     ///< rad, same for the rotations
  int pairs = 0;
};

/// Solves X_BC. Preconditions: the same number of poses in both lists, at
/// least 3, with rotations about at least two different axes between them.
/// Throws std::invalid_argument for a bad input and std::runtime_error when
/// ViSP's solver fails.
HandEyeResult CalibrateEyeToHand(const std::vector<Eigen::Isometry3d>& X_BG, const std::vector<Eigen::Isometry3d>& X_CT);

/// The residual of a given X_BC over the pairs (the X_GT, rms figures).
HandEyeResult EyeToHandResidual(const std::vector<Eigen::Isometry3d>& X_BG, const std::vector<Eigen::Isometry3d>& X_CT,
                                const Eigen::Isometry3d& X_BC);

}  // namespace femservo::perception

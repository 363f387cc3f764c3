#pragma once
/// @file
/// Depth from a separate depth camera D registered onto the colour camera
/// C's pixel grid, for sources that do not align it themselves (librealsense's
/// rs2::align does the same for a RealSense).

#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "perception/camera_intrinsics.h"

namespace femservo::perception {

/// Each depth pixel is back-projected through D's lens, moved into C by
/// X_CD and projected through C's lens; it covers the colour pixels between
/// the images of its two opposite corners (so that a depth camera coarser
/// than the colour one leaves no holes), and where several land on one colour
/// pixel the nearest wins (what C sees). Depth keeps its units: the output
/// holds z along C's axis in the input's depth units.
///
/// Holds the depth camera's corner rays: the lens is undistorted once.
class DepthRegistration {
 public:
  /// Throws std::invalid_argument for invalid intrinsics or an X_CD that is
  /// not finite.
  DepthRegistration(const CameraIntrinsics& depth, const Eigen::Isometry3d& X_CD, const CameraIntrinsics& color);

  /// `depth_units` (CV_16UC1 of the depth camera's size; 0 = no depth) onto
  /// the colour grid in `out` (CV_16UC1 of the colour size; 0 where no depth
  /// pixel lands). Throws std::invalid_argument for another size or type.
  void Register(const cv::Mat& depth_units, double depth_scale, cv::Mat* out) const;

  const CameraIntrinsics& depth() const { return depth_; }
  const CameraIntrinsics& color() const { return color_; }

 private:
  CameraIntrinsics depth_, color_;
  Eigen::Isometry3d X_CD_;
  std::vector<Eigen::Vector2d> corner_rays_;  // (w + 1) x (h + 1): pixel (u, v)'s corner (u - 1/2, v - 1/2)
};

}  // namespace femservo::perception

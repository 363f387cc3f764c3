#pragma once
/// @file
/// The normalised ray (x/z, y/z) of every pixel of a camera, computed once:
/// back-projecting a frame through a distorted lens costs a table read per
/// pixel instead of an undistortion.

#include <vector>

#include <Eigen/Core>

#include "perception/camera_intrinsics.h"

namespace femservo::perception {

class PixelRays {
 public:
  /// Makes the table for `k` unless it is already the one held (cheap then).
  /// Throws std::invalid_argument for invalid intrinsics.
  void Update(const CameraIntrinsics& k);

  /// (x/z, y/z) of pixel (u, v), which must lie in the image; NaN where the
  /// lens model does not reach.
  Eigen::Vector2f At(int u, int v) const {
    if (!distorted_) return {x_per_z_[static_cast<size_t>(u)], y_per_z_[static_cast<size_t>(v)]};
    return table_[static_cast<size_t>(v) * static_cast<size_t>(k_.width_px) + static_cast<size_t>(u)];
  }
  const CameraIntrinsics& intrinsics() const { return k_; }

 private:
  bool valid_ = false;
  bool distorted_ = false;
  CameraIntrinsics k_;
  std::vector<float> x_per_z_, y_per_z_;  // pinhole: separable
  std::vector<Eigen::Vector2f> table_;    // distorted: one per pixel
};

}  // namespace femservo::perception

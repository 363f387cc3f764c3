#pragma once
/// @file
/// One decoded RGB-D frame: colour and the depth aligned to it.

#include <cstdint>

#include <opencv2/core.hpp>

#include "perception/camera_intrinsics.h"

namespace femservo::perception {

/// A colour image and its aligned depth image, as the perception core uses
/// them (decoded; the wire encodings live in image_codec.h).
struct RgbdImage {
  int64_t seq = 0;       ///< the source frame's counter
  int64_t utime = 0;     ///< exposure time, us
  CameraIntrinsics intrinsics;
  cv::Mat color;         ///< CV_8UC3, RGB order, intrinsics' size
  cv::Mat depth;         ///< CV_16UC1, depth units; 0 = no measurement
  double depth_scale = 0.001;  ///< m per depth unit

  /// Depth of pixel (u, v) in m; 0 when missing.
  double DepthAt(int u, int v) const { return depth_scale * depth.at<uint16_t>(v, u); }
};

}  // namespace femservo::perception

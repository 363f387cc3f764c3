#pragma once
/// @file
/// The masked, valid depth pixels of a frame back-projected into the camera
/// frame C, kept on their pixel grid so that neighbours are found by index.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "perception/pixel_rays.h"
#include "perception/rgbd_image.h"

namespace femservo::perception {

/// Points (m, in C) of the pixels of `roi`, row-major, surrounded by a border
/// of `pad` empty pixels so that a (2 pad + 1)^2 window never leaves the
/// buffer. A point with z == 0 is "no point" (outside the mask or no depth).
struct OrganizedCloud {
  cv::Rect roi;  ///< px, the image pixels covered
  int pad = 0;   ///< empty pixels on each side of roi in `points`
  std::vector<Eigen::Vector3f> points;

  int stride() const { return roi.width + 2 * pad; }
  int rows() const { return roi.height + 2 * pad; }
  /// Index in `points` of image pixel (u, v), which must lie in roi.
  int Index(int u, int v) const { return (v - roi.y + pad) * stride() + (u - roi.x + pad); }
};

/// What BackProjectMasked counted.
struct BackProjectionCounts {
  int mask_pixels = 0;   ///< non-zero pixels of the mask
  int valid_points = 0;  ///< of those, with depth in [min_depth, max_depth]
};

/// Back-projects the pixels where `mask` (CV_8UC1) is non-zero and the depth
/// of `image` lies in [min_depth, max_depth] (m) into `out`, through the
/// image's lens (`rays`, updated to image.intrinsics here and kept by the
/// caller from frame to frame: the lens model's undistortion is then made
/// once per camera, not once per frame), whose roi becomes
/// the mask's bounding box (empty for an empty mask) and whose border is
/// `pad` px. Reuses out's storage. Throws std::invalid_argument when the mask,
/// the depth image and the intrinsics disagree in size or type, when the
/// intrinsics are invalid (zero, negative or not finite focal lengths) or
/// when depth_scale is not finite and > 0.
BackProjectionCounts BackProjectMasked(const cv::Mat& mask, const RgbdImage& image, double min_depth, double max_depth,
                                       int pad, PixelRays* rays, OrganizedCloud* out);

}  // namespace femservo::perception

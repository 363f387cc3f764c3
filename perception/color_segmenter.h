#pragma once
/// @file
/// Colour segmentation of the object into a point cloud in the camera frame
/// (paper III-B: colour threshold, intersection with the aligned depth,
/// back-projection), then outlier removal on the pixel grid and voxel grid.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "common/name_value.h"
#include "perception/cloud_filter.h"
#include "perception/hsv_thresholds.h"
#include "perception/organized_cloud.h"
#include "perception/rgbd_image.h"

namespace femservo::perception {

struct SegmenterOptions {
  HsvThresholds hsv;
  int open_px = 3;        ///< morphological opening kernel (removes specks), px; 0 = none
  int close_px = 5;       ///< closing kernel (fills small holes), px; 0 = none
  double min_depth = 0.2; ///< m, depth outside [min_depth, max_depth] is ignored
  double max_depth = 3.0;
  CloudFilterOptions filter;

  /// The filter's keys stand beside the others (voxel_leaf, outlier_*).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(hsv).Doc("the object's colour band, OpenCV 8-bit HSV"));
    a->Visit(FEMSERVO_NVP(open_px).Doc("px, morphological opening (0: none)").Range(0, 31));
    a->Visit(FEMSERVO_NVP(close_px).Doc("px, closing (0: none)").Range(0, 31));
    a->Visit(FEMSERVO_NVP(min_depth).Doc("m").Range(0.0, 20.0));
    a->Visit(FEMSERVO_NVP(max_depth).Doc("m").Range(min_depth, 20.0));
    filter.Serialize(a);
  }
  /// Throws std::invalid_argument naming the bad value.
  void Validate() const;
};

/// What one frame gave.
struct SegmentedCloud {
  std::vector<Eigen::Vector3f> points_C;  ///< m, in C, after filtering
  int mask_pixels = 0;                    ///< object pixels after morphology
  int raw_points = 0;                     ///< of those, with valid depth (before filtering)
  int outliers = 0;                       ///< of raw_points, removed as outliers
};

/// Segments frames; holds its workspaces (HSV image, masks, clouds).
class ColorSegmenter {
 public:
  explicit ColorSegmenter(const SegmenterOptions& options);

  /// image.color RGB CV_8UC3 and image.depth CV_16UC1 of the intrinsics'
  /// size (as RgbdImageFromMessage makes them). Throws std::invalid_argument when
  /// they are not, or the intrinsics or depth_scale are invalid.
  SegmentedCloud Segment(const RgbdImage& image);

  /// The cleaned mask of the last frame (CV_8UC1, 255 = object).
  const cv::Mat& mask() const { return mask_; }
  const SegmenterOptions& options() const { return options_; }

 private:
  SegmenterOptions options_;
  CloudFilter filter_;
  cv::Mat hsv_, mask_, tmp_;
  cv::Mat open_kernel_, close_kernel_;
  PixelRays rays_;
  OrganizedCloud raw_;
};

}  // namespace femservo::perception

#pragma once
/// @file
/// Outlier removal and down-sampling of the segmented cloud: statistical
/// outlier removal on the pixel grid (organized_outlier_filter.h), then PCL's
/// VoxelGrid (kept out of this header).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/name_value.h"
#include "perception/organized_cloud.h"
#include "perception/organized_outlier_filter.h"

namespace femservo::perception {

struct CloudFilterOptions {
  double voxel_leaf = 0.006;       ///< m, VoxelGrid leaf size; 0 = no down-sampling
  int outlier_window_px = 2;       ///< outlier neighbours searched in a (2 w + 1)^2 pixel window
  int outlier_neighbours = 8;      ///< K of the mean neighbour distance; 0 = no outlier removal
  double outlier_std_ratio = 2.0;  ///< drop points whose mean neighbour distance exceeds mean + ratio std
  bool outlier_depth_relative = true;  ///< that distance judged against what is usual at the point's depth

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(voxel_leaf).Doc("m, VoxelGrid leaf (0: no down-sampling)").Range(0.0, 0.1));
    a->Visit(
        FEMSERVO_NVP(outlier_window_px).Doc("neighbours come from the (2 w + 1)^2 pixels around a point").Range(1, 4));
    const int window = 2 * outlier_window_px + 1;
    a->Visit(FEMSERVO_NVP(outlier_neighbours)
                 .Doc("K of the mean neighbour distance (0: no outlier removal)")
                 .Range(0, window * window - 1));
    a->Visit(FEMSERVO_NVP(outlier_std_ratio)
                 .Doc("outlier: mean distance > mean + ratio std over the frame")
                 .Range(0.1, 10.0));
    a->Visit(FEMSERVO_NVP(outlier_depth_relative)
                 .Doc("judge each point's mean distance against the frame's law for its depth (d ~ c z^q), not one "
                      "figure for the frame"));
  }
  /// Throws std::invalid_argument naming the bad value.
  void Validate() const;
  OrganizedOutlierOptions outlier() const {
    return {outlier_window_px, outlier_neighbours, outlier_std_ratio, outlier_depth_relative};
  }
};

/// What one Filter call removed.
struct CloudFilterCounts {
  int outliers = 0;  ///< valid points removed as outliers (before the voxel grid)
};

/// Filters clouds; holds its workspaces and PCL's clouds between calls.
class CloudFilter {
 public:
  /// Throws std::invalid_argument (see CloudFilterOptions::Validate).
  explicit CloudFilter(const CloudFilterOptions& options);
  ~CloudFilter();
  CloudFilter(CloudFilter&&) noexcept;
  CloudFilter& operator=(CloudFilter&&) noexcept;

  /// Outlier removal on the grid, then the voxel grid (centroid of each
  /// occupied voxel), of an organised cloud in any frame (m). The outliers go
  /// first so that a flying pixel is never averaged into a surface voxel.
  /// Precondition: in.pad >= options().outlier_window_px.
  CloudFilterCounts Filter(const OrganizedCloud& in, std::vector<Eigen::Vector3f>* out);

  const CloudFilterOptions& options() const { return options_; }

 private:
  struct Impl;
  CloudFilterOptions options_;
  OrganizedOutlierFilter outliers_;
  std::vector<Eigen::Vector3f> inliers_;
  std::unique_ptr<Impl> impl_;
};

/// Writes points (m) as a binary .pcd file (open with pcl_viewer). Throws
/// std::runtime_error naming the path when it cannot.
void SavePcd(const std::string& path, const std::vector<Eigen::Vector3f>& points);

}  // namespace femservo::perception

#pragma once
/// @file
/// Down-sampling and outlier removal of the segmented cloud (PCL VoxelGrid
/// and StatisticalOutlierRemoval, kept out of this header).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace femservo::perception {

struct CloudFilterOptions {
  double voxel_leaf = 0.006;   ///< m, VoxelGrid leaf size; 0 = no down-sampling
  int outlier_neighbours = 8;  ///< StatisticalOutlierRemoval mean-K; 0 = no outlier removal
  double outlier_std_ratio = 2.0;  ///< drop points whose mean neighbour distance exceeds mean + ratio std

  /// Throws std::invalid_argument naming the bad value.
  void Validate() const;
};

/// Filters clouds; holds PCL's clouds and search tree between calls.
class CloudFilter {
 public:
  explicit CloudFilter(const CloudFilterOptions& options);
  ~CloudFilter();
  CloudFilter(CloudFilter&&) noexcept;
  CloudFilter& operator=(CloudFilter&&) noexcept;

  /// Voxel grid, then statistical outlier removal, of points in any frame (m).
  void Filter(const std::vector<Eigen::Vector3f>& in, std::vector<Eigen::Vector3f>* out);

  const CloudFilterOptions& options() const { return options_; }

 private:
  struct Impl;
  CloudFilterOptions options_;
  std::unique_ptr<Impl> impl_;
};

/// Writes points (m) as a binary .pcd file (open with pcl_viewer). Throws
/// std::runtime_error naming the path when it cannot.
void SavePcd(const std::string& path, const std::vector<Eigen::Vector3f>& points);

}  // namespace femservo::perception

#pragma once
/// @file
/// Statistical outlier removal on the pixel grid: PCL's
/// StatisticalOutlierRemoval criterion with the neighbours taken from a pixel
/// window instead of a kd-tree, so it costs O(points) and reads memory in order.

#include <vector>

#include <Eigen/Core>

#include "perception/organized_cloud.h"

namespace femservo::perception {

struct OrganizedOutlierOptions {
  int window_px = 2;      ///< neighbours are searched in the (2 window_px + 1)^2 pixels around a point
  int neighbours = 8;     ///< K: mean distance to the K nearest (3D) points of the window; 0 = filter off
  double std_ratio = 2.0; ///< a point is an outlier when its mean distance > mean + std_ratio std (over the cloud)

  /// Throws std::invalid_argument naming the bad value: window_px outside
  /// [1, 4], neighbours outside [0, (2 window_px + 1)^2 - 1], std_ratio
  /// outside (0, 10].
  void Validate() const;
};

/// For every point p of an organised cloud, d(p) = mean distance (m) to its
/// K nearest points among the valid pixels of its window. A point with fewer
/// than K valid pixels in its window is isolated, hence an outlier (PCL's
/// kd-tree would have found its neighbours farther away). With mu and sigma
/// the mean and standard deviation of d over the other points, p is kept when
/// d(p) <= mu + std_ratio sigma. Flying pixels at depth edges and specks of
/// wrong depth have far neighbours on the grid and are removed; a cluster of
/// more than K wrong points that agree with each other is not (as with PCL).
///
/// Holds its workspace: no allocation per frame once the largest cloud is seen.
class OrganizedOutlierFilter {
 public:
  /// Throws std::invalid_argument (see Validate).
  explicit OrganizedOutlierFilter(const OrganizedOutlierOptions& options);

  /// Appends the kept points of `cloud` to `out` (cleared first), in row
  /// order, and returns how many valid points were removed. Precondition:
  /// cloud.pad >= window_px (as BackProjectMasked(..., pad) makes it).
  /// With neighbours == 0 every valid point is kept. Throws
  /// std::invalid_argument when the precondition is broken.
  int Apply(const OrganizedCloud& cloud, std::vector<Eigen::Vector3f>* out);

  /// The threshold of the last Apply (m); +inf when nothing was filtered.
  double threshold() const { return threshold_; }
  const OrganizedOutlierOptions& options() const { return options_; }

 private:
  OrganizedOutlierOptions options_;
  std::vector<int> offsets_;           // index offsets of the window's pixels, without the centre
  std::vector<float> xs_, ys_, zs_;     // the grid as planes, "no point" far away
  std::vector<float> mean_distance_;   // per pixel of the last cloud; < 0 = no point, +inf = isolated
  double threshold_ = 0.0;
};

}  // namespace femservo::perception

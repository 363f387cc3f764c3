#pragma once
/// @file
/// Statistical outlier removal on the pixel grid: PCL's
/// StatisticalOutlierRemoval criterion with the neighbours taken from a pixel
/// window instead of a kd-tree, so it costs O(points) and reads memory in order.

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "perception/organized_cloud.h"

namespace femservo::perception {

struct OrganizedOutlierOptions {
  int window_px = 2;      ///< neighbours are searched in the (2 window_px + 1)^2 pixels around a point
  int neighbours = 8;     ///< K: mean distance to the K nearest (3D) points of the window; 0 = filter off
  double std_ratio = 2.0; ///< a point is an outlier when its mean distance > mean + std_ratio std (over the cloud)
  /// Judge each point's mean distance against what is usual at its depth
  /// (see OrganizedOutlierFilter) rather than against one figure for the frame.
  bool depth_relative = true;

  /// Throws std::invalid_argument naming the bad value: window_px outside
  /// [1, 4], neighbours outside [0, (2 window_px + 1)^2 - 1], std_ratio
  /// outside (0, 10].
  void Validate() const;
};

/// For every point p of an organised cloud, d(p) = mean distance (m) to its
/// K nearest points among the valid pixels of its window. A point with fewer
/// than K valid pixels in its window is isolated, hence an outlier (PCL's
/// kd-tree would have found its neighbours farther away).
///
/// Absolute (depth_relative false): with mu and sigma the mean and standard
/// deviation of d over the other points, p is kept when
/// d(p) <= mu + std_ratio sigma: PCL's StatisticalOutlierRemoval.
///
/// Depth-relative (the default): the grid's spacing grows as z and a stereo
/// camera's noise as z², so one threshold for a frame with near and far
/// surfaces keeps the far surface's outliers or removes its good points. The
/// frame's own law d ≈ c z^q is fitted (least squares on log d, log z; q = 1,
/// the spacing's law, when the depths span less than ±5 %), and the test
/// above is made on s(p) = d(p) / (c z(p)^q) instead of d, with mu and sigma
/// taken per depth range (z to 1.25 z, from the nearest point) where a range
/// holds 300 points or more, over the frame elsewhere: the noise's share of d
/// grows with depth, so its spread does too.
///
/// Both estimate twice: the second time over the points within the first
/// threshold (a few hundred flying pixels a metre away would otherwise
/// inflate sigma enough to hide outliers a centimetre off). Flying pixels at
/// depth edges and specks of wrong depth have far neighbours on the grid and
/// are removed; a cluster of more than K wrong points that agree with each
/// other is not (as with PCL).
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

  /// The last Apply's threshold on d (m) at depth z (m): the same at every
  /// depth when absolute; +inf when nothing was filtered.
  double ThresholdAt(double z) const;
  /// The fitted law d ≈ c z^q of the last Apply (c = 1, q = 0 when absolute).
  double law_c() const { return law_c_; }
  double law_q() const { return law_q_; }
  const OrganizedOutlierOptions& options() const { return options_; }

 private:
  OrganizedOutlierOptions options_;
  std::vector<int> offsets_;           // index offsets of the window's pixels, without the centre
  std::vector<float> xs_, ys_, zs_;     // the grid as planes, "no point" far away
  std::vector<float> mean_distance_;   // per pixel of the last cloud; < 0 = no point, +inf = isolated
  /// Fits d ≈ c z^q over the counted points and sets s_ = d / (c z^q);
  /// false when fewer than two points are counted.
  bool FitDepthLaw();
  /// Sets range_threshold_ (and threshold_, the frame's) from the counted
  /// points; false when fewer than two are counted.
  bool EstimateThresholds(bool per_range);
  int RangeOf(double log_z) const;

  static constexpr int kRanges = 16;

  std::vector<float> s_;                           // per pixel: d or d / (c z^q); < 0 = no point, +inf = isolated
  std::vector<uint8_t> counted_;                   // per pixel: in the current estimate
  std::vector<float> log_z_, log_d_;               // per pixel of the last cloud (depth-relative)
  std::vector<uint8_t> range_;                     // per pixel: its depth range (depth-relative)
  double log_z0_ = 0.0;                            // log of the nearest depth: range 0 starts there
  double threshold_ = 0.0;                         // on s, the frame's
  std::array<double, kRanges> range_threshold_{};  // on s, each depth range's
  double law_c_ = 1.0, law_q_ = 0.0;
};

}  // namespace femservo::perception

#pragma once
/// @file
/// A D435-like depth error model for the simulated camera.

#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

namespace femservo::perception {

/// Parameters of DepthNoiseModel (SI units).
struct DepthNoiseOptions {
  /// Std of the depth error at z = 1 m (m); it grows as z^2 like a stereo
  /// camera's (D435: ~1.5 mm at 0.5 m with the default 0.006).
  double sigma_at_1m = 0.006;
  /// No depth where the angle between the surface normal and the viewing ray
  /// exceeds this (rad), as on a stereo camera at grazing angles.
  double max_incidence = 1.30;
  /// No depth within edge_width_px of a jump larger than edge_jump (m) or of
  /// the object's silhouette (stereo edge artefacts).
  double edge_jump = 0.02;
  int edge_width_px = 1;
  /// Probability of a missing depth pixel anywhere on the surface.
  double dropout_probability = 0.002;
  /// Valid range of the sensor, m.
  double min_range = 0.2;
  double max_range = 6.0;
};

/// Turns the rasterizer's exact depth into sensor depth (uint16 units of
/// depth_scale m, 0 = none). Holds its random tables: no allocation per frame.
class DepthNoiseModel {
 public:
  /// Throws std::invalid_argument for negative sigmas, probabilities outside
  /// [0, 1] or a depth_scale <= 0.
  DepthNoiseModel(const DepthNoiseOptions& options, double depth_scale, uint32_t seed);

  /// `depth_m` CV_32FC1 (+inf = no surface), `cos_incidence` CV_32FC1 (|n . ray|).
  /// Writes `out` (CV_16UC1, same size).
  void Apply(const cv::Mat& depth_m, const cv::Mat& cos_incidence, cv::Mat* out);

  const DepthNoiseOptions& options() const { return options_; }
  double depth_scale() const { return depth_scale_; }

 private:
  DepthNoiseOptions options_;
  double depth_scale_;
  double min_cos_;
  std::mt19937 rng_;
  std::vector<float> normal_table_;   // standard normal samples
  std::vector<float> uniform_table_;  // U(0, 1) samples
};

}  // namespace femservo::perception

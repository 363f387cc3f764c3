#pragma once
/// @file
/// The orthographic view of a 3D panel with equal axes: one scale for x, y
/// and z, so a 1 mm step is as long on screen along every axis (before the
/// view's foreshortening, which is a rotation).

#include <vector>

#include <Eigen/Core>

#include "procs/plots/canvas.h"

namespace femservo::plots {

class EqualAxesView {
 public:
  /// The cube of side = the largest range of `points_data` (NaN skipped;
  /// at least `min_side`), centred on their bounding box, seen from
  /// (azimuth, elevation) after `R_display_data`, scaled to fit the pixel
  /// box [top_left, bottom_right]. Throws std::invalid_argument if
  /// `R_display_data` is not a rotation.
  EqualAxesView(const std::vector<Eigen::Vector3d>& points_data, const Eigen::Matrix3d& R_display_data,
                double azimuth_deg, double elevation_deg, Point top_left, Point bottom_right, double min_side);

  /// Pixel of a data point.
  Point Project(const Eigen::Vector3d& p_data) const;
  /// The cube: centre and half side, in data units.
  const Eigen::Vector3d& centre() const { return centre_; }
  double half_side() const { return half_side_; }
  /// Pixels per data unit, the same along every axis.
  double scale_px() const { return scale_px_; }

 private:
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  double half_side_ = 1.0;
  Eigen::Matrix<double, 2, 3> P_screen_data_;  ///< orthonormal rows (screen x right, screen y up)
  double scale_px_ = 1.0;
  Point origin_px_;
};

}  // namespace femservo::plots

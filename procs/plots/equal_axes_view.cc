#include "procs/plots/equal_axes_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

namespace femservo::plots {

EqualAxesView::EqualAxesView(const std::vector<Eigen::Vector3d>& points_data, const Eigen::Matrix3d& R_display_data,
                             double azimuth_deg, double elevation_deg, Point top_left, Point bottom_right,
                             double min_side) {
  if (!(R_display_data * R_display_data.transpose()).isIdentity(1e-9) ||
      std::abs(R_display_data.determinant() - 1.0) > 1e-9) {
    throw std::invalid_argument("EqualAxesView: R_display_data is not a rotation");
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& p : points_data) {
    if (!p.allFinite()) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (!lo.allFinite()) lo = hi = Eigen::Vector3d::Zero();
  centre_ = 0.5 * (lo + hi);
  half_side_ = 0.5 * std::max((hi - lo).maxCoeff(), min_side);
  const double a = azimuth_deg * M_PI / 180.0;
  const double e = elevation_deg * M_PI / 180.0;
  Eigen::Matrix<double, 2, 3> P_screen_display;
  P_screen_display << -std::sin(a), std::cos(a), 0.0,  //
      -std::cos(a) * std::sin(e), -std::sin(a) * std::sin(e), std::cos(e);
  P_screen_data_ = P_screen_display * R_display_data;
  // Scale and place the projected cube's corners in the pixel box.
  Eigen::Vector2d s_lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d s_hi = -s_lo;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d u((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    const Eigen::Vector2d s = P_screen_data_ * (half_side_ * u);
    s_lo = s_lo.cwiseMin(s);
    s_hi = s_hi.cwiseMax(s);
  }
  const double w = bottom_right.x - top_left.x;
  const double h = bottom_right.y - top_left.y;
  scale_px_ = std::min(w / (s_hi.x() - s_lo.x()), h / (s_hi.y() - s_lo.y()));
  const Eigen::Vector2d mid = 0.5 * (s_lo + s_hi);
  origin_px_ = {0.5 * (top_left.x + bottom_right.x) - scale_px_ * mid.x(),
                0.5 * (top_left.y + bottom_right.y) + scale_px_ * mid.y()};
}

Point EqualAxesView::Project(const Eigen::Vector3d& p_data) const {
  const Eigen::Vector2d s = P_screen_data_ * (p_data - centre_);
  return {origin_px_.x + scale_px_ * s.x(), origin_px_.y - scale_px_ * s.y()};
}

}  // namespace femservo::plots

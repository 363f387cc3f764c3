#include "perception/depth_registration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace femservo::perception {

DepthRegistration::DepthRegistration(const CameraIntrinsics& depth, const Eigen::Isometry3d& X_CD,
                                     const CameraIntrinsics& color)
    : depth_(depth), color_(color), X_CD_(X_CD) {
  depth.Validate();
  color.Validate();
  if (!X_CD.matrix().allFinite()) throw std::invalid_argument("X_CD must be finite");
  std::vector<Eigen::Vector2d> corners;
  corners.reserve(static_cast<size_t>(depth.width_px + 1) * (depth.height_px + 1));
  for (int v = 0; v <= depth.height_px; ++v) {
    for (int u = 0; u <= depth.width_px; ++u) corners.emplace_back(u - 0.5, v - 0.5);
  }
  corner_rays_ = depth.Normalize(corners);
}

void DepthRegistration::Register(const cv::Mat& depth_units, double depth_scale, cv::Mat* out) const {
  if (depth_units.type() != CV_16UC1 || depth_units.cols != depth_.width_px || depth_units.rows != depth_.height_px) {
    throw std::invalid_argument("DepthRegistration: the depth image must be CV_16UC1 of the depth camera's " +
                                std::to_string(depth_.width_px) + "x" + std::to_string(depth_.height_px) + " px, got " +
                                std::to_string(depth_units.cols) + "x" + std::to_string(depth_units.rows));
  }
  if (!(std::isfinite(depth_scale) && depth_scale > 0.0)) throw std::invalid_argument("depth_scale must be > 0");
  out->create(color_.height_px, color_.width_px, CV_16UC1);
  out->setTo(cv::Scalar(0));
  const int w = depth_.width_px, cw = color_.width_px, ch = color_.height_px;
  const double inv_scale = 1.0 / depth_scale;
  for (int v = 0; v < depth_.height_px; ++v) {
    const uint16_t* row = depth_units.ptr<uint16_t>(v);
    for (int u = 0; u < w; ++u) {
      if (row[u] == 0) continue;
      const double z = depth_scale * row[u];
      // The images in C of the pixel's opposite corners at its depth; its
      // centre gives the depth C sees.
      const Eigen::Vector2d& n0 = corner_rays_[static_cast<size_t>(v) * (w + 1) + u];
      const Eigen::Vector2d& n1 = corner_rays_[static_cast<size_t>(v + 1) * (w + 1) + (u + 1)];
      if (!n0.allFinite() || !n1.allFinite()) continue;  // beyond the depth lens' reach
      const Eigen::Vector2d nc = 0.5 * (n0 + n1);
      const Eigen::Vector3d p0 = X_CD_ * Eigen::Vector3d(n0.x() * z, n0.y() * z, z);
      const Eigen::Vector3d p1 = X_CD_ * Eigen::Vector3d(n1.x() * z, n1.y() * z, z);
      const Eigen::Vector3d centre_C = X_CD_ * Eigen::Vector3d(nc.x() * z, nc.y() * z, z);
      if (!(p0.z() > 0.0 && p1.z() > 0.0)) continue;  // behind the colour camera
      const Eigen::Vector2d px[2] = {color_.Project(p0), color_.Project(p1)};
      if (!px[0].allFinite() || !px[1].allFinite()) continue;
      const double units = std::round(centre_C.z() * inv_scale);
      if (!(units >= 1.0 && units <= 65535.0)) continue;
      const uint16_t value = static_cast<uint16_t>(units);
      const int u0 = std::max(0, static_cast<int>(std::ceil(std::min(px[0].x(), px[1].x()))));
      const int u1 = std::min(cw - 1, static_cast<int>(std::floor(std::max(px[0].x(), px[1].x()))));
      const int v0 = std::max(0, static_cast<int>(std::ceil(std::min(px[0].y(), px[1].y()))));
      const int v1 = std::min(ch - 1, static_cast<int>(std::floor(std::max(px[0].y(), px[1].y()))));
      for (int y = v0; y <= v1; ++y) {
        uint16_t* o = out->ptr<uint16_t>(y);
        for (int x = u0; x <= u1; ++x) {
          if (o[x] == 0 || value < o[x]) o[x] = value;
        }
      }
    }
  }
}

}  // namespace femservo::perception

#include "perception/pixel_rays.h"

namespace femservo::perception {

void PixelRays::Update(const CameraIntrinsics& k) {
  if (valid_ && k == k_) return;
  k.Validate();
  k_ = k;
  distorted_ = k.HasDistortion();
  x_per_z_.assign(static_cast<size_t>(k.width_px), 0.0f);
  y_per_z_.assign(static_cast<size_t>(k.height_px), 0.0f);
  for (int u = 0; u < k.width_px; ++u) x_per_z_[static_cast<size_t>(u)] = static_cast<float>((u - k.cx_px) / k.fx_px);
  for (int v = 0; v < k.height_px; ++v) y_per_z_[static_cast<size_t>(v)] = static_cast<float>((v - k.cy_px) / k.fy_px);
  table_.clear();
  if (distorted_) {
    std::vector<Eigen::Vector2d> pixels;
    pixels.reserve(static_cast<size_t>(k.width_px) * static_cast<size_t>(k.height_px));
    for (int v = 0; v < k.height_px; ++v) {
      for (int u = 0; u < k.width_px; ++u) pixels.emplace_back(u, v);
    }
    const std::vector<Eigen::Vector2d> rays = k.Normalize(pixels);
    table_.resize(rays.size());
    for (size_t i = 0; i < rays.size(); ++i) table_[i] = rays[i].cast<float>();
  }
  valid_ = true;
}

}  // namespace femservo::perception

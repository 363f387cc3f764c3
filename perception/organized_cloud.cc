#include "perception/organized_cloud.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace femservo::perception {
namespace {

void CheckInput(const cv::Mat& mask, const RgbdImage& image, int pad) {
  image.intrinsics.Validate();
  const cv::Size size(image.intrinsics.width_px, image.intrinsics.height_px);
  if (mask.type() != CV_8UC1 || mask.size() != size || image.depth.type() != CV_16UC1 || image.depth.size() != size) {
    throw std::invalid_argument("BackProjectMasked: need a CV_8UC1 mask and a CV_16UC1 depth image of " +
                                std::to_string(size.width) + "x" + std::to_string(size.height) + " px, got " +
                                std::to_string(mask.cols) + "x" + std::to_string(mask.rows) + " and " +
                                std::to_string(image.depth.cols) + "x" + std::to_string(image.depth.rows));
  }
  if (!(std::isfinite(image.depth_scale) && image.depth_scale > 0.0)) {
    throw std::invalid_argument("depth_scale " + std::to_string(image.depth_scale) + " must be finite and > 0");
  }
  if (pad < 0 || pad > 16) throw std::invalid_argument("pad " + std::to_string(pad) + " px outside [0, 16]");
}

}  // namespace

BackProjectionCounts BackProjectMasked(const cv::Mat& mask, const RgbdImage& image, double min_depth, double max_depth,
                                       int pad, PixelRays* rays, OrganizedCloud* out) {
  CheckInput(mask, image, pad);
  rays->Update(image.intrinsics);
  out->roi = cv::boundingRect(mask);
  out->pad = pad;
  out->points.assign(static_cast<size_t>(out->stride()) * out->rows(), Eigen::Vector3f::Zero());
  BackProjectionCounts counts;
  if (out->roi.empty()) return counts;
  // Depth units accepted: d in [lo, hi] (0 = no depth is always refused).
  const double lo = std::max(1.0, std::ceil(min_depth / image.depth_scale));
  const double hi = std::floor(max_depth / image.depth_scale);
  const uint16_t lo_units = static_cast<uint16_t>(std::min(lo, 65535.0));
  const uint16_t hi_units = static_cast<uint16_t>(std::min(hi, 65535.0));
  const float scale = static_cast<float>(image.depth_scale);
  const cv::Rect& r = out->roi;
  for (int v = r.y; v < r.y + r.height; ++v) {
    const uint8_t* m = mask.ptr<uint8_t>(v);
    const uint16_t* d = image.depth.ptr<uint16_t>(v);
    Eigen::Vector3f* row = &out->points[out->Index(r.x, v)];
    for (int i = 0; i < r.width; ++i) {
      const int u = r.x + i;
      if (m[u] == 0) continue;
      ++counts.mask_pixels;
      if (d[u] < lo_units || d[u] > hi_units || hi < lo) continue;
      const Eigen::Vector2f ray = rays->At(u, v);
      if (!std::isfinite(ray.x())) continue;  // beyond the lens model's reach
      const float z = scale * d[u];
      row[i] = Eigen::Vector3f(ray.x() * z, ray.y() * z, z);
      ++counts.valid_points;
    }
  }
  return counts;
}

}  // namespace femservo::perception

#include "procs/camera_capture/depth_range_check.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <spdlog/fmt/fmt.h>

namespace femservo {

std::optional<std::string> CheckDepthRange(const cv::Mat& depth, double depth_scale, double min_m, double max_m) {
  std::vector<uint16_t> z;
  int samples = 0;
  for (int v = 0; v < depth.rows; v += 4) {
    const uint16_t* row = depth.ptr<uint16_t>(v);
    for (int u = 0; u < depth.cols; u += 4, ++samples) {
      if (row[u] != 0) z.push_back(row[u]);
    }
  }
  if (z.empty() || 100 * z.size() < static_cast<size_t>(samples)) return std::nullopt;
  std::nth_element(z.begin(), z.begin() + static_cast<long>(z.size() / 2), z.end());
  const double units = z[z.size() / 2];
  const double median = depth_scale * units;
  if (median >= min_m && median <= max_m) return std::nullopt;
  // Scales of common devices and datasets: D400 (1 mm), D405 and L515
  // (0.1 mm, 0.25 mm), 0.125 mm, TUM RGB-D (1/5000 m).
  std::string fits;
  for (double s : {0.001, 0.0005, 0.00025, 0.0002, 0.000125, 0.0001, 0.00005}) {
    if (s != depth_scale && s * units >= min_m && s * units <= max_m) {
      fits += fmt::format("{}{:g} gives {:.2f} m", fits.empty() ? "" : ", ", s, s * units);
    }
  }
  const std::string hint = fits.empty() ? "" : "; a wrong depth_scale? " + fits;
  return fmt::format(
      "median depth {:.2f} m (depth_scale {:g} m per unit) is outside the working range "
      "[{:.2f}, {:.2f}] m (min_depth, max_depth){}",
      median, depth_scale, min_m, max_m, hint);
}

}  // namespace femservo

#include "perception/depth_noise_model.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace femservo::perception {
namespace {
// Tables read from a random start with a random odd stride each frame: noise
// that looks independent between pixels and frames for a fraction of the cost
// of drawing 300k normal samples per frame.
constexpr size_t kTableSize = size_t{1} << 18;
}  // namespace

DepthNoiseModel::DepthNoiseModel(const DepthNoiseOptions& options, double depth_scale, uint32_t seed)
    : options_(options), depth_scale_(depth_scale), rng_(seed) {
  if (!(options.sigma_at_1m >= 0.0)) throw std::invalid_argument("depth noise sigma_at_1m must be >= 0");
  if (!(options.dropout_probability >= 0.0 && options.dropout_probability <= 1.0)) {
    throw std::invalid_argument("dropout_probability " + std::to_string(options.dropout_probability) +
                                " outside [0, 1]");
  }
  if (!(depth_scale > 0.0)) throw std::invalid_argument("depth_scale must be > 0");
  if (options.edge_width_px < 0 || options.edge_width_px > 10) throw std::invalid_argument("edge_width_px outside [0, 10]");
  min_cos_ = std::cos(options.max_incidence);
  normal_table_.resize(kTableSize);
  uniform_table_.resize(kTableSize);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (size_t i = 0; i < kTableSize; ++i) {
    normal_table_[i] = normal(rng_);
    uniform_table_[i] = uniform(rng_);
  }
}

void DepthNoiseModel::Apply(const cv::Mat& depth_m, const cv::Mat& cos_incidence, cv::Mat* out) {
  const int w = depth_m.cols, h = depth_m.rows;
  out->create(h, w, CV_16UC1);
  size_t k = rng_() % kTableSize;
  const size_t stride = (rng_() % 1024) * 2 + 1;
  const size_t mask = kTableSize - 1;
  const int e = options_.edge_width_px;
  const float jump = static_cast<float>(options_.edge_jump);
  const double max_units = std::numeric_limits<uint16_t>::max();
  for (int y = 0; y < h; ++y) {
    const float* d = depth_m.ptr<float>(y);
    const float* c = cos_incidence.ptr<float>(y);
    uint16_t* o = out->ptr<uint16_t>(y);
    for (int x = 0; x < w; ++x) {
      o[x] = 0;
      const float z = d[x];
      if (!std::isfinite(z) || z < options_.min_range || z > options_.max_range || c[x] < min_cos_) continue;
      bool edge = false;
      for (int dy = -e; dy <= e && !edge; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= h) continue;
        const float* dr = depth_m.ptr<float>(yy);
        for (int dx = -e; dx <= e; ++dx) {
          const int xx = x + dx;
          if (xx < 0 || xx >= w) continue;
          if (!(std::abs(dr[xx] - z) <= jump)) {  // also true for +inf (silhouette)
            edge = true;
            break;
          }
        }
      }
      if (edge) continue;
      k = (k + stride) & mask;
      if (uniform_table_[k] < options_.dropout_probability) continue;
      const double noisy = z + options_.sigma_at_1m * z * z * normal_table_[(k * 7 + 1) & mask];
      const double units = std::round(noisy / depth_scale_);
      if (units >= 1.0 && units <= max_units) o[x] = static_cast<uint16_t>(units);
    }
  }
}

}  // namespace femservo::perception

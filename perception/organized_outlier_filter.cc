#include "perception/organized_outlier_filter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace femservo::perception {
namespace {

constexpr int kMaxWindowPx = 4;
constexpr int kMaxNeighbours = (2 * kMaxWindowPx + 1) * (2 * kMaxWindowPx + 1) - 1;
constexpr int kMaxFixedK = 24;  // K up to a 5 x 5 window's: compiled per K, the K nearest held in registers
constexpr int kPasses = 2;      // estimates of mean and std (see Apply)
constexpr float kNoPoint = -1.0f;
constexpr double kMinLogDepthSpread = 0.05;  // std of log z below which the depth law's exponent is not fitted
constexpr double kRangeWidth = 1.25;         // a depth range spans z to 1.25 z
constexpr double kMinRangePoints = 300;      // points for a range's own estimate
constexpr float kIsolated = std::numeric_limits<float>::infinity();
// "No point" sits kFar m away on each axis: its squared distance to any
// point (< 100 m away) exceeds kValidSquared, and stays finite in float.
constexpr float kFar = 1e12f;
constexpr float kValidSquared = 1e20f;
constexpr float kFarSquared = 1e30f;

// Neighbouring centres done together: for one window offset their
// neighbours are contiguous in memory, so each operation is one SIMD
// instruction (Eigen's packets: SSE2 is the x86-64 baseline).
constexpr int kLanes = 4;
using Lanes = Eigen::Array<float, kLanes, 1>;

Eigen::Map<const Lanes> LanesAt(const float* plane, int i) { return Eigen::Map<const Lanes>(plane + i); }

struct Planes {
  const float* x;
  const float* y;
  const float* z;
  int stride;
  int rows;
};

/// For each valid pixel of the rows [r, rows - r) of `g`: the mean distance
/// to its K nearest valid pixels among `offsets`, or kIsolated when fewer
/// than K are valid. KC > 0 fixes K at compile time; KC == 0 takes k.
/// Reads up to kLanes - 1 values past the last pixel (the planes' slack).
template <int KC>
void MeanDistances(const Planes& g, int r, const std::vector<int>& offsets, int k_runtime, float* mean_distance) {
  const int k = KC > 0 ? KC : k_runtime;
  for (int row = r; row < g.rows - r; ++row) {
    const int row_end = (row + 1) * g.stride - r;
    for (int i0 = row * g.stride + r; i0 < row_end; i0 += kLanes) {
      const Lanes cz = LanesAt(g.z, i0);
      if (!(cz < kFar).any()) continue;
      const Lanes cx = LanesAt(g.x, i0), cy = LanesAt(g.y, i0);
      // Per lane, the K smallest squared distances so far, ascending. A new
      // one is inserted without a branch: best[j] <- min(best[j], max(best[j-1], d2)).
      Lanes best[KC > 0 ? KC : kMaxNeighbours];
      for (int j = 0; j < k; ++j) best[j].setConstant(kFarSquared);
      Lanes valid = Lanes::Zero();
      for (const int o : offsets) {
        const Lanes d2 = (LanesAt(g.x, i0 + o) - cx).square() + (LanesAt(g.y, i0 + o) - cy).square() +
                         (LanesAt(g.z, i0 + o) - cz).square();
        valid += (d2 < kValidSquared).cast<float>();
        for (int j = k - 1; j > 0; --j) best[j] = best[j].min(best[j - 1].max(d2));
        best[0] = best[0].min(d2);
      }
      Lanes sum = Lanes::Zero();
      for (int j = 0; j < k; ++j) sum += best[j].sqrt();
      const Lanes mean = sum / static_cast<float>(k);
      for (int l = 0; l < kLanes && i0 + l < row_end; ++l) {
        if (cz[l] < kFar) mean_distance[i0 + l] = valid[l] < k ? kIsolated : mean[l];
      }
    }
  }
}

using MeanDistancesFn = void (*)(const Planes&, int, const std::vector<int>&, int, float*);

template <size_t... I>
constexpr std::array<MeanDistancesFn, sizeof...(I)> FixedKernels(std::index_sequence<I...>) {
  return {{&MeanDistances<static_cast<int>(I) + 1>...}};
}

MeanDistancesFn KernelFor(int k) {
  static constexpr std::array<MeanDistancesFn, kMaxFixedK> kFixed = FixedKernels(std::make_index_sequence<kMaxFixedK>{});
  return k <= kMaxFixedK ? kFixed[k - 1] : &MeanDistances<0>;
}

}  // namespace

void OrganizedOutlierOptions::Validate() const {
  if (window_px < 1 || window_px > kMaxWindowPx) {
    throw std::invalid_argument("outlier_window_px " + std::to_string(window_px) + " outside [1, " +
                                std::to_string(kMaxWindowPx) + "]");
  }
  const int most = (2 * window_px + 1) * (2 * window_px + 1) - 1;
  if (neighbours < 0 || neighbours > most) {
    throw std::invalid_argument("outlier_neighbours " + std::to_string(neighbours) + " outside [0, " +
                                std::to_string(most) + "] (the window of " + std::to_string(window_px) + " px)");
  }
  if (!(std_ratio > 0.0 && std_ratio <= 10.0)) {
    throw std::invalid_argument("outlier_std_ratio " + std::to_string(std_ratio) + " outside (0, 10]");
  }
}

OrganizedOutlierFilter::OrganizedOutlierFilter(const OrganizedOutlierOptions& options) : options_(options) {
  options_.Validate();
}

int OrganizedOutlierFilter::Apply(const OrganizedCloud& cloud, std::vector<Eigen::Vector3f>* out) {
  out->clear();
  threshold_ = std::numeric_limits<double>::infinity();
  range_threshold_.fill(threshold_);
  law_c_ = 1.0;
  law_q_ = 0.0;
  const std::vector<Eigen::Vector3f>& p = cloud.points;
  if (p.empty()) return 0;
  const int k = options_.neighbours;
  if (k == 0) {
    for (const Eigen::Vector3f& q : p) {
      if (q.z() > 0.0f) out->push_back(q);
    }
    return 0;
  }
  const int r = options_.window_px;
  if (cloud.pad < r || p.size() != static_cast<size_t>(cloud.stride()) * cloud.rows()) {
    throw std::invalid_argument("OrganizedOutlierFilter: cloud border " + std::to_string(cloud.pad) +
                                " px is narrower than the window " + std::to_string(r) + " px, or its size is wrong");
  }
  const int stride = cloud.stride();
  offsets_.clear();
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx != 0 || dy != 0) offsets_.push_back(dy * stride + dx);
    }
  }
  // The grid as x, y, z planes with "no point" kFar away: no branch in the
  // kernel (a far pixel is never among the K nearest unless fewer than K
  // are valid, which the kernel counts). The border of `pad` empty pixels
  // and kLanes of slack keep every read inside the planes.
  xs_.assign(p.size() + kLanes, kFar);
  ys_.assign(p.size() + kLanes, kFar);
  zs_.assign(p.size() + kLanes, kFar);
  for (size_t i = 0; i < p.size(); ++i) {
    if (!(p[i].z() > 0.0f)) continue;
    xs_[i] = p[i].x();
    ys_[i] = p[i].y();
    zs_[i] = p[i].z();
  }
  mean_distance_.assign(p.size(), kNoPoint);
  const Planes planes{xs_.data(), ys_.data(), zs_.data(), stride, cloud.rows()};
  KernelFor(k)(planes, r, offsets_, k, mean_distance_.data());

  // mean + ratio std, estimated over every point, then again over the points
  // within that first threshold (see the class comment). `counted_` marks the
  // points of the current estimate; s_ is d, or d / (c z^q) when relative.
  const bool relative = options_.depth_relative;
  counted_.assign(p.size(), 0);
  s_.assign(p.size(), kNoPoint);
  if (relative) {
    log_z_.assign(p.size(), 0.0f);
    log_d_.assign(p.size(), 0.0f);
  }
  for (size_t i = 0; i < p.size(); ++i) {
    const float d = mean_distance_[i];
    if (d < 0.0f) continue;
    s_[i] = d;
    if (d == kIsolated) continue;
    counted_[i] = 1;
    if (relative) {
      log_z_[i] = std::log(p[i].z());
      log_d_[i] = std::log(std::max(d, 1e-9f));
    }
  }
  if (relative) {
    // Depth ranges a factor kRangeWidth wide from the nearest point.
    float log_z_min = std::numeric_limits<float>::infinity();
    for (size_t i = 0; i < p.size(); ++i) {
      if (counted_[i]) log_z_min = std::min(log_z_min, log_z_[i]);
    }
    log_z0_ = log_z_min;
    range_.assign(p.size(), 0);
    for (size_t i = 0; i < p.size(); ++i) {
      if (counted_[i]) range_[i] = static_cast<uint8_t>(RangeOf(log_z_[i]));
    }
  }
  for (int pass = 0; pass < kPasses; ++pass) {
    if (relative && !FitDepthLaw()) break;
    if (!EstimateThresholds(relative)) break;
    for (size_t i = 0; i < p.size(); ++i)
      counted_[i] = counted_[i] && s_[i] <= range_threshold_[relative ? range_[i] : 0];
  }
  int removed = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const float v = s_[i];
    if (v == kNoPoint) continue;
    if (v != kIsolated && v <= range_threshold_[relative ? range_[i] : 0]) {
      out->push_back(p[i]);
    } else {
      ++removed;
    }
  }
  return removed;
}

int OrganizedOutlierFilter::RangeOf(double log_z) const {
  const int r = static_cast<int>(std::floor((log_z - log_z0_) / std::log(kRangeWidth)));
  return std::clamp(r, 0, kRanges - 1);
}

double OrganizedOutlierFilter::ThresholdAt(double z) const {
  const double t = range_threshold_[options_.depth_relative ? RangeOf(std::log(z)) : 0];
  return t * law_c_ * std::pow(z, law_q_);
}

bool OrganizedOutlierFilter::EstimateThresholds(bool per_range) {
  // mean + ratio std of s over the counted points: for the frame, and for
  // each depth range with kMinRangePoints of them (the others take the frame's).
  std::array<double, kRanges + 1> sum{}, sum_sq{}, n{};
  for (size_t i = 0; i < s_.size(); ++i) {
    if (!counted_[i]) continue;
    const double v = s_[i];
    const size_t r = per_range ? range_[i] + 1 : 0;
    sum[0] += v, sum_sq[0] += v * v, n[0] += 1.0;
    if (r > 0) sum[r] += v, sum_sq[r] += v * v, n[r] += 1.0;
  }
  if (n[0] < 2.0) return false;
  const auto threshold = [&](size_t r) {
    const double mu = sum[r] / n[r];
    return mu + options_.std_ratio * std::sqrt(std::max(0.0, (sum_sq[r] - sum[r] * mu) / (n[r] - 1.0)));
  };
  const double frame = threshold(0);
  for (int r = 0; r < kRanges; ++r) {
    range_threshold_[r] = per_range && n[r + 1] >= kMinRangePoints ? threshold(r + 1) : frame;
  }
  threshold_ = frame;
  return true;
}

bool OrganizedOutlierFilter::FitDepthLaw() {
  // Least squares of log d = log c + q log z over the counted points.
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (size_t i = 0; i < counted_.size(); ++i) {
    if (!counted_[i]) continue;
    const double x = log_z_[i], y = log_d_[i];
    n += 1.0, sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  if (n < 2.0) return false;
  const double mx = sx / n, my = sy / n, vxx = sxx / n - mx * mx;
  law_q_ = vxx > kMinLogDepthSpread * kMinLogDepthSpread ? std::clamp((sxy / n - mx * my) / vxx, 0.0, 3.0) : 1.0;
  const double log_c = my - law_q_ * mx;
  law_c_ = std::exp(log_c);
  const float lc = static_cast<float>(log_c), q = static_cast<float>(law_q_);
  for (size_t i = 0; i < s_.size(); ++i) {
    if (s_[i] >= 0.0f && s_[i] != kIsolated) s_[i] = std::exp(log_d_[i] - lc - q * log_z_[i]);
  }
  return true;
}

}  // namespace femservo::perception

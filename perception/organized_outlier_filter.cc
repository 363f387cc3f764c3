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
  // within that first threshold: a few hundred flying pixels a metre away
  // would otherwise inflate the std enough to hide outliers a centimetre off.
  for (int pass = 0; pass < kPasses; ++pass) {
    double sum = 0.0, sum_sq = 0.0;
    int n = 0;
    for (const float d : mean_distance_) {
      if (d < 0.0f || d == kIsolated || !(d <= threshold_)) continue;  // no point, isolated, beyond the last threshold
      sum += d;
      sum_sq += static_cast<double>(d) * d;
      ++n;
    }
    if (n < 2) break;
    const double mu = sum / n;
    threshold_ = mu + options_.std_ratio * std::sqrt(std::max(0.0, (sum_sq - sum * mu) / (n - 1)));
  }
  int removed = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const float d = mean_distance_[i];
    if (d == kNoPoint) continue;
    if (d != kIsolated && d <= threshold_) {
      out->push_back(p[i]);
    } else {
      ++removed;
    }
  }
  return removed;
}

}  // namespace femservo::perception

#include "fem_server/tracking/robust_threshold.h"

#include <algorithm>
#include <cmath>

namespace femservo::fem {
namespace {
constexpr size_t kMaxSample = 2048;
constexpr double kGoldenFraction = 0.6180339887498949;  // (sqrt(5) - 1) / 2
}  // namespace

double RobustThreshold(const std::vector<double>& distances, double k, double min_margin,
                       double max_distance, std::vector<double>* scratch) {
  if (distances.empty()) return max_distance;
  std::vector<double>& s = *scratch;
  // Of more than kMaxSample distances, kMaxSample at the golden-ratio
  // (Weyl) sequence of positions: spread over the whole set like a stride,
  // but without a period to alias with (a stride of 10 over pairs whose
  // every 20th is an outlier sampled half outliers). The median and MAD of
  // 2,048 values are within a few percent of sigma of those of all (the
  // threshold, median + 4.4 MAD, within about 0.2 sigma); the
  // two selections over all 5,000 were 3 % of a fem_server step.
  const size_t n = distances.size();
  if (n <= kMaxSample) {
    s.assign(distances.begin(), distances.end());
  } else {
    s.resize(kMaxSample);
    double u = 0.0;
    for (size_t k = 0; k < kMaxSample; ++k) {
      u += kGoldenFraction;
      u -= u >= 1.0 ? 1.0 : 0.0;
      s[k] = distances[std::min(n - 1, static_cast<size_t>(u * static_cast<double>(n)))];
    }
  }
  const size_t mid = s.size() / 2;
  std::nth_element(s.begin(), s.begin() + mid, s.end());
  const double median = s[mid];
  for (double& d : s) d = std::abs(d - median);
  std::nth_element(s.begin(), s.begin() + mid, s.end());
  const double mad = s[mid];
  return std::min(max_distance, median + std::max(min_margin, k * 1.4826 * mad));
}

}  // namespace femservo::fem

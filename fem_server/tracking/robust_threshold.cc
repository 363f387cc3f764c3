#include "fem_server/tracking/robust_threshold.h"

#include <algorithm>
#include <cmath>

namespace femservo::fem {

double RobustThreshold(const std::vector<double>& distances, double k, double min_margin,
                       double max_distance, std::vector<double>* scratch) {
  if (distances.empty()) return max_distance;
  std::vector<double>& s = *scratch;
  s.assign(distances.begin(), distances.end());
  const size_t mid = s.size() / 2;
  std::nth_element(s.begin(), s.begin() + mid, s.end());
  const double median = s[mid];
  for (double& d : s) d = std::abs(d - median);
  std::nth_element(s.begin(), s.begin() + mid, s.end());
  const double mad = s[mid];
  return std::min(max_distance, median + std::max(min_margin, k * 1.4826 * mad));
}

}  // namespace femservo::fem

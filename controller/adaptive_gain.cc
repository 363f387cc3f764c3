#include "controller/adaptive_gain.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace femservo::control {

double AdaptiveGain::operator()(double error_norm) const {
  const double span = lambda_0 - lambda_inf;
  if (span <= 0.0 || slope_0 <= 0.0) return lambda_0;
  return span * std::exp(-slope_0 * error_norm / span) + lambda_inf;
}

void AdaptiveGain::Validate() const {
  if (!(lambda_inf > 0.0) || !(lambda_0 >= lambda_inf) || !(slope_0 >= 0.0)) {
    throw std::invalid_argument("AdaptiveGain: need 0 < lambda_inf (" + std::to_string(lambda_inf) +
                                ") <= lambda_0 (" + std::to_string(lambda_0) + ") and slope_0 (" +
                                std::to_string(slope_0) + ") >= 0");
  }
}

}  // namespace femservo::control

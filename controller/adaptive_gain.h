#pragma once
/// @file
/// A gain that is high near convergence and lower far from it.

namespace femservo::control {

/// lambda(e) = (lambda_0 - lambda_inf) exp(-slope_0 |e| / (lambda_0 - lambda_inf)) + lambda_inf,
/// the adaptive gain of visual servoing (as ViSP's vpAdaptiveGain): lambda_0
/// at zero error, lambda_inf for large errors, `slope_0` = d lambda / d|e| at 0.
/// With lambda_0 == lambda_inf it is the constant gain of eq. 26.
struct AdaptiveGain {
  double lambda_0 = 1.5;    ///< 1/s, gain at zero error
  double lambda_inf = 1.5;  ///< 1/s, gain for large errors
  double slope_0 = 0.0;     ///< 1/(s m), slope at zero error

  /// The gain for an error of norm `error_norm` (m).
  double operator()(double error_norm) const;
  /// Throws std::invalid_argument unless 0 < lambda_inf <= lambda_0 and slope_0 >= 0.
  void Validate() const;
};

}  // namespace femservo::control

#include "controller/damped_pseudo_inverse.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace femservo::control {

DampedPseudoInverseSolver::DampedPseudoInverseSolver(double sigma_threshold, double mu_max)
    : sigma_threshold_(sigma_threshold), mu_max_(mu_max) {
  if (!(sigma_threshold >= 0.0) || !(mu_max >= 0.0)) {
    throw std::invalid_argument("DampedPseudoInverse: sigma_threshold " + std::to_string(sigma_threshold) +
                                " and mu_max " + std::to_string(mu_max) + " must be >= 0");
  }
}

const PseudoInverse& DampedPseudoInverseSolver::Compute(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  if (A.size() == 0) throw std::invalid_argument("DampedPseudoInverse: empty matrix");
  if (!A.allFinite()) throw std::invalid_argument("DampedPseudoInverse: matrix has NaN or Inf");
  svd_.compute(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  result_.singular_values = svd_.singularValues();
  const Eigen::VectorXd& s = result_.singular_values;
  const double s_max = s(0);
  const double s_min = s(s.size() - 1);
  result_.condition_number = s_min > 0.0 ? s_max / s_min : std::numeric_limits<double>::infinity();
  double mu2 = 0.0;
  if (sigma_threshold_ > 0.0 && s_min < sigma_threshold_) {
    const double r = s_min / sigma_threshold_;
    mu2 = (1.0 - r * r) * mu_max_ * mu_max_;
  }
  result_.damping = std::sqrt(mu2);
  const double zero = 1e-12 * s_max;
  inv_s_.resize(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    inv_s_(i) = (mu2 > 0.0) ? s(i) / (s(i) * s(i) + mu2) : (s(i) > zero ? 1.0 / s(i) : 0.0);
  }
  scaled_v_ = svd_.matrixV();
  scaled_v_ *= inv_s_.asDiagonal();
  result_.inverse.resize(A.cols(), A.rows());
  result_.inverse.noalias() = scaled_v_ * svd_.matrixU().transpose();
  return result_;
}

PseudoInverse DampedPseudoInverse(const Eigen::Ref<const Eigen::MatrixXd>& A, double sigma_threshold,
                                  double mu_max) {
  DampedPseudoInverseSolver solver(sigma_threshold, mu_max);
  return solver.Compute(A);
}

}  // namespace femservo::control

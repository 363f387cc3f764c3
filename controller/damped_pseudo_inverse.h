#pragma once
/// @file
/// Pseudo-inverse by SVD with damping that grows near rank loss.

#include <Eigen/Core>
#include <Eigen/SVD>

namespace femservo::control {

/// Result of DampedPseudoInverse.
struct PseudoInverse {
  /// n x m, the damped pseudo-inverse of the m x n input.
  Eigen::MatrixXd inverse;
  /// Singular values, descending (min(m, n) of them).
  Eigen::VectorXd singular_values;
  /// sigma_max / sigma_min over the first min(m, n) singular values; +inf when
  /// sigma_min is zero.
  double condition_number = 0.0;
  /// Damping mu applied (0 when the matrix is well conditioned).
  double damping = 0.0;
};

/// The damped least-squares pseudo-inverse A^+ = V diag(s / (s^2 + mu^2)) U^T.
///
/// mu = 0 while the smallest singular value is above `sigma_threshold`; below
/// it, mu^2 = (1 - (s_min / sigma_threshold)^2) mu_max^2 (Nakamura–Hanafusa /
/// Maciejewski–Klein), so the inverse stays bounded by 1 / (2 mu_max) as the
/// matrix loses rank instead of blowing up. With sigma_threshold = 0 this is
/// the plain Moore–Penrose pseudo-inverse (singular values below 1e-12 s_max
/// treated as zero).
///
/// Throws std::invalid_argument for an empty or non-finite matrix or a
/// negative threshold or damping.
PseudoInverse DampedPseudoInverse(const Eigen::Ref<const Eigen::MatrixXd>& A, double sigma_threshold,
                                  double mu_max);

/// The same computation with its workspace kept between calls: after the
/// first call with a given size, Compute() does not allocate (controller loop).
class DampedPseudoInverseSolver {
 public:
  DampedPseudoInverseSolver(double sigma_threshold, double mu_max);
  /// Computes the damped pseudo-inverse of A; see DampedPseudoInverse.
  const PseudoInverse& Compute(const Eigen::Ref<const Eigen::MatrixXd>& A);
  const PseudoInverse& result() const { return result_; }

 private:
  double sigma_threshold_;
  double mu_max_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::VectorXd inv_s_;
  Eigen::MatrixXd scaled_v_;
  PseudoInverse result_;
};

}  // namespace femservo::control

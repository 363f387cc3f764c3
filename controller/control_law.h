#pragma once
/// @file
/// The deformation control law of the paper (eq. 26) and its baselines.
///
/// Model (eq. 25), in the camera frame C, for F feature points:
///
///     dx_f/dt = J_D V_G + gamma,        V_G = [v_G; w_G]  (m/s, rad/s)
///
/// with J_D (3F x 6) the deformation Jacobian and gamma (3F, m/s) the motion
/// the features would have with the gripper at rest. Imposing the exponential
/// decrease de/dt = -lambda e of e = x_f - x_f* gives eq. 26:
///
///     V_G = -J_D^+ (lambda e + gamma)
///
/// Baselines: the quasi-static law V_G = -J_S^+ lambda e (eq. 11, no gamma)
/// and the model-free law with a Broyden-estimated Jacobian (no gamma).
/// More than two feature points are combined by weighted least squares:
/// J^+ is the pseudo-inverse of W^(1/2) J applied to W^(1/2) (lambda e + gamma),
/// W = diag(w_i I_3).
///
/// Worked example (one feature, the gripper 10 cm to its left and the object
/// rigid, so J_D = [I_3, -[p_GF]_x], gamma = 0): an error e = (0, 0, 0.01) m
/// with lambda = 1.5 gives v_G = (0, 0, -0.015) m/s plus the small rotation of
/// the minimum-norm solution.

#include <string>

#include <Eigen/Core>

#include "controller/adaptive_gain.h"
#include "controller/damped_pseudo_inverse.h"

namespace femservo::control {

enum class Law { kDynamic, kQuasiStatic, kBroyden };

/// "dynamic", "quasi_static", "broyden".
const char* LawName(Law law);
/// Inverse of LawName; throws std::invalid_argument naming the value.
Law LawFromName(const std::string& name);

struct ControlLawParams {
  Law law = Law::kDynamic;
  AdaptiveGain gain;                  ///< lambda, 1/s (constant 1.5 as in the paper by default)
  double sigma_threshold = 1e-3;      ///< damping starts when the smallest singular value of J falls below
  double mu_max = 1e-2;               ///< damping at rank loss
  double max_linear_speed = 0.10;     ///< m/s, |v_G| saturation (direction kept)
  double max_angular_speed = 0.50;    ///< rad/s, |w_G| saturation (direction kept)
  /// Throws std::invalid_argument naming the bad value.
  void Validate() const;
};

/// What one control cycle needs. Sizes: 3F rows, F >= 1.
struct ControlInput {
  Eigen::MatrixXd J;        ///< 3F x 6: J_D, J_S or the Broyden estimate, in C
  Eigen::VectorXd gamma;    ///< 3F, m/s (used by Law::kDynamic only; empty = zero)
  Eigen::VectorXd x_f;      ///< 3F, m, measured feature positions in C
  Eigen::VectorXd x_star;   ///< 3F, m, targets in C
  Eigen::VectorXd weights;  ///< F, > 0 (empty = all 1)
};

struct ControlOutput {
  Eigen::Matrix<double, 6, 1> V_G_C = Eigen::Matrix<double, 6, 1>::Zero();  ///< [v; w] in C
  Eigen::VectorXd error;         ///< 3F, e = x_f - x_f*, m
  double error_norm = 0.0;       ///< |e|, m
  double max_feature_error = 0;  ///< max_i |e_i|, m
  double gain = 0.0;             ///< lambda used, 1/s
  double condition_number = 0;   ///< of W^(1/2) J
  double damping = 0.0;          ///< mu applied by the pseudo-inverse
  double saturation_scale = 1.0; ///< 1 = as computed, < 1 = scaled down to the speed limits
};

/// Eq. 26 with a preallocated workspace: after the first call for a given F,
/// Compute() does not allocate.
class ControlLaw {
 public:
  /// Throws std::invalid_argument for bad params.
  explicit ControlLaw(const ControlLawParams& params);

  /// One control cycle. Throws std::invalid_argument when sizes disagree or an
  /// input is not finite (the caller turns that into a stop command).
  const ControlOutput& Compute(const ControlInput& in);

  const ControlLawParams& params() const { return params_; }

 private:
  ControlLawParams params_;
  DampedPseudoInverseSolver pinv_;
  Eigen::MatrixXd weighted_J_;
  Eigen::VectorXd rhs_;
  ControlOutput out_;
};

}  // namespace femservo::control

#include "controller/feasibility.h"

#include <cstdio>
#include <stdexcept>

#include "controller/damped_pseudo_inverse.h"

namespace femservo::control {
namespace {
constexpr double kFeasibilitySigma = 0.005;
}  // namespace

Feasibility CheckFeasibility(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& e,
                             const FeasibilityLimits& limits) {
  if (J.cols() != 6 || J.rows() != e.size() || e.size() == 0) {
    throw std::invalid_argument("feasibility: J must be 3F x 6 and e 3F");
  }
  Feasibility f;
  if (!J.allFinite() || !e.allFinite()) {
    f.feasible = false;
    f.message = "model or targets not finite";
    return f;
  }
  // Damped below 5 mm of feature motion per m or rad of gripper motion: two
  // features leave the rotation about the line joining them barely coupled
  // (singular value ~1e-4 for the foam block); undamped, that direction
  // turned a reachable 1 cm target into "15 m / 176 rad".
  const PseudoInverse p = DampedPseudoInverse(J, kFeasibilitySigma, kFeasibilitySigma);
  const Eigen::VectorXd delta = -(p.inverse * e);
  f.predicted_residual = (e + J * delta).norm();
  f.translation = delta.head<3>().norm();
  f.rotation = delta.tail<3>().norm();
  char buf[256];
  if (f.predicted_residual > limits.refuse_residual) {
    f.feasible = false;
    std::snprintf(buf, sizeof(buf), "no gripper motion reaches the targets: predicted residual %.1f mm > %.1f mm",
                  1e3 * f.predicted_residual, 1e3 * limits.refuse_residual);
  } else if (f.translation > limits.max_translation || f.rotation > limits.max_rotation) {
    f.feasible = false;
    std::snprintf(buf, sizeof(buf), "targets need a gripper motion of %.0f mm / %.2f rad, more than %.0f mm / %.2f rad",
                  1e3 * f.translation, f.rotation, 1e3 * limits.max_translation, limits.max_rotation);
  } else if (f.predicted_residual > limits.warn_residual) {
    f.warning = true;
    std::snprintf(buf, sizeof(buf), "targets only approximately reachable: predicted residual %.1f mm",
                  1e3 * f.predicted_residual);
  } else {
    std::snprintf(buf, sizeof(buf), "reachable: gripper motion %.0f mm / %.2f rad, residual %.2f mm",
                  1e3 * f.translation, f.rotation, 1e3 * f.predicted_residual);
  }
  f.message = buf;
  return f;
}

}  // namespace femservo::control

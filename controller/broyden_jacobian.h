#pragma once
/// @file
/// Model-free baseline: a deformation Jacobian estimated online from the
/// measured feature motion (Broyden's rank-one update), for comparison with
/// the FEM-based J_D.

#include <Eigen/Core>

namespace femservo::control {

class BroydenJacobian {
 public:
  /// `rate` in (0, 1]: fraction of the secant correction applied per update.
  /// `min_motion`: updates with |dr| below it are skipped (noise would dominate).
  explicit BroydenJacobian(double rate = 0.1, double min_motion = 1e-4);

  /// Starts from `J0` (3F x 6; e.g. the rigid-body Jacobian or one FEM J_D).
  void Reset(const Eigen::Ref<const Eigen::MatrixXd>& J0);

  /// J <- J + rate (dx - J dr) dr^T / (dr^T dr), where dx (3F) is the measured
  /// feature displacement and dr (6) the gripper displacement [v dt; w dt] over
  /// the same interval. Returns false (no change) when |dr| < min_motion or an
  /// input is not finite or of the wrong size.
  bool Update(const Eigen::Ref<const Eigen::VectorXd>& dx, const Eigen::Ref<const Eigen::VectorXd>& dr);

  const Eigen::MatrixXd& J() const { return J_; }

 private:
  double rate_;
  double min_motion_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd residual_;
};

}  // namespace femservo::control

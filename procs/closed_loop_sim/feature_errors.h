#pragma once
/// @file
/// The closed-loop simulator's errors of each feature point against the
/// task's current target: as the controller measures it and as it truly is.

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "controller/servo_inputs.h"
#include "perception/scene_truth.h"

namespace femservo {

/// One feature point's errors (C frame, m). NaN where a position is unknown.
struct FeatureError {
  Eigen::Vector3d measured_error =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< measured - target
  double true_error = std::numeric_limits<double>::quiet_NaN();             ///< |true - target|
  Eigen::Vector3d p_C_true = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< the true marker
};

/// Errors of the features `ids` against `target` (3 per id, in that order):
/// measured from the newest valid entry of `features` with the id, true from
/// the marker of `truth` with the id (truth may be null: not rendered yet).
std::vector<FeatureError> ErrorsAgainstTarget(const std::vector<int>& ids, const Eigen::VectorXd& target,
                                              const control::FeatureMeasurement& features,
                                              const perception::SceneTruth* truth);

}  // namespace femservo

#include "procs/closed_loop_sim/feature_errors.h"

namespace femservo {

std::vector<FeatureError> ErrorsAgainstTarget(const std::vector<int>& ids, const Eigen::VectorXd& target,
                                              const control::FeatureMeasurement& features,
                                              const perception::SceneTruth* truth) {
  std::vector<FeatureError> out(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    const int id = ids[i];
    const Eigen::Index row = 3 * static_cast<Eigen::Index>(i);
    Eigen::Vector3d measured = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    for (size_t j = 0; j < features.ids.size(); ++j) {
      if (features.ids[j] == id && features.valid[j])
        measured = features.p_C.segment<3>(3 * static_cast<Eigen::Index>(j));
    }
    for (size_t m = 0; truth != nullptr && m < truth->markers.size(); ++m) {
      if (truth->markers[m].id == id) out[i].p_C_true = truth->markers[m].p_CM;
    }
    out[i].measured_error = measured - target.segment<3>(row);
    out[i].true_error = (out[i].p_C_true - target.segment<3>(row)).norm();
  }
  return out;
}

}  // namespace femservo

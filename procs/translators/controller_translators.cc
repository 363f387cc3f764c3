#include "procs/translators/controller_translators.h"

#include <string>

#include "procs/runtime/config_eigen.h"

namespace femservo {
namespace {
std::string Str(int64_t v) { return std::to_string(v); }
}  // namespace

ValidationResult CheckTask(const task_t& m) {
  if (m.action < task_t::ACTION_START || m.action > task_t::ACTION_RESUME)
    return "action " + Str(m.action) + " unknown";
  if (m.action != task_t::ACTION_START) return std::nullopt;
  if (m.header.frame != "C") return "frame '" + m.header.frame + "', expected C";
  if (m.n_features < 1 || m.n_features > 100) return "n_features = " + Str(m.n_features) + " outside [1, 100]";
  if (m.n_steps < 1 || m.n_steps > 1000) return "n_steps = " + Str(m.n_steps) + " outside [1, 1000]";
  if (m.n_targets != 3 * m.n_features * m.n_steps) return "n_targets must be 3 n_features n_steps";
  try {
    TaskSpecFromMessage(m).Validate();
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

void FeatureMeasurementFromMessage(const feature_points_t& m, double received, control::FeatureMeasurement* out) {
  out->received = received;
  out->seq = m.header.seq;
  out->utime = m.header.utime;
  out->ids.assign(m.ids.begin(), m.ids.end());
  out->p_C = Eigen::Map<const Eigen::VectorXd>(m.p_C.data(), m.n3);
  out->valid.assign(m.valid.begin(), m.valid.end());
}

void ModelSnapshotFromMessage(const deformation_model_t& m, double received, control::ModelSnapshot* out) {
  out->received = received;
  out->seq = m.header.seq;
  out->utime = m.header.utime;
  out->valid = m.valid && m.status != deformation_model_t::STATUS_INVALID;
  out->tracked = m.status == deformation_model_t::STATUS_TRACKED;
  out->tracking_residual = m.tracking_residual;
  out->ids.assign(m.feature_ids.begin(), m.feature_ids.end());
  const Eigen::Index n = m.n3;
  out->J_D.resize(n, 6);
  out->J_S.resize(n, 6);
  for (Eigen::Index r = 0; r < n; ++r) {
    for (int c = 0; c < 6; ++c) {
      out->J_D(r, c) = m.J_D[static_cast<size_t>(r)][c];
      out->J_S(r, c) = m.J_S[static_cast<size_t>(r)][c];
    }
  }
  // fem_server sends an all-zero J_S when it computes none (compute_J_S: false).
  out->has_J_S = n > 0 && !out->J_S.isZero(0.0);
  out->gamma = Eigen::Map<const Eigen::VectorXd>(m.gamma.data(), n);
  out->x_f = Eigen::Map<const Eigen::VectorXd>(m.x_f.data(), n);
}

control::TaskSpec TaskSpecFromMessage(const task_t& m) {
  control::TaskSpec s;
  s.feature_ids.assign(m.feature_ids.begin(), m.feature_ids.end());
  const int per_step = 3 * m.n_features;
  for (int k = 0; k < m.n_steps; ++k) {
    s.targets.push_back(Eigen::Map<const Eigen::VectorXd>(m.targets_C.data() + k * per_step, per_step));
  }
  if (m.tolerance > 0.0) s.tolerance = m.tolerance;
  s.hold = m.hold;
  s.timeout = m.timeout;
  return s;
}

control::RobotPose RobotPoseFromMessage(const robot_state_t& m, double received) {
  const Eigen::Isometry3d X_BG = PoseFromRowMajor(m.X_BG), X_CG = PoseFromRowMajor(m.X_CG);
  control::RobotPose pose;
  pose.received = received;
  pose.p_BG = X_BG.translation();
  pose.R_BC = X_BG.linear() * X_CG.linear().transpose();
  return pose;
}

}  // namespace femservo

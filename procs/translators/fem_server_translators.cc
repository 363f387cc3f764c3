#include "procs/translators/fem_server_translators.h"

#include <string>

#include "procs/runtime/config_eigen.h"

namespace femservo {

RobotSample RobotSampleFromMessage(const robot_state_t& m, double received) {
  RobotSample s;
  s.X_CG = PoseFromRowMajor(m.X_CG);
  s.X_BG = PoseFromRowMajor(m.X_BG);
  for (int k = 0; k < 6; ++k) s.V_G_C(k) = m.V_G_C[k];
  s.seq = m.header.seq;
  s.utime = m.header.utime;
  s.received = received;
  return s;
}

void CloudSampleFromMessage(const point_cloud_t& m, double received, CloudSample* out) {
  out->p_CY = Eigen::Map<const Eigen::Matrix3Xf>(m.xyz.data(), 3, m.n);
  out->seq = m.header.seq;
  out->utime = m.header.utime;
  out->received = received;
}

int8_t StatusToWire(ModelStatus status) {
  switch (status) {
    case ModelStatus::kTracked: return deformation_model_t::STATUS_TRACKED;
    case ModelStatus::kUntracked: return deformation_model_t::STATUS_UNTRACKED;
    case ModelStatus::kRecovered: return deformation_model_t::STATUS_RECOVERED;
    case ModelStatus::kInvalid: break;
  }
  return deformation_model_t::STATUS_INVALID;
}

void DeformationModelToMessage(const TrackedModel& model, const StepReport& report, const RobotSample& robot,
                               double step_time, deformation_model_t* m) {
  const LoadedObject& object = model.object();
  const int F = static_cast<int>(object.feature_nodes.size());
  m->header.frame = "C";
  m->source_seq = robot.seq;
  m->source_utime = robot.utime;
  m->cloud_seq = report.cloud_seq;
  m->cloud_utime = report.cloud_utime;
  m->n_features = F;
  m->feature_ids = object.feature_ids;
  m->n3 = 3 * F;
  m->J_D.assign(static_cast<size_t>(3 * F), std::vector<double>(6, 0.0));
  m->J_S.assign(static_cast<size_t>(3 * F), std::vector<double>(6, 0.0));
  m->gamma.assign(static_cast<size_t>(3 * F), 0.0);
  m->x_f.assign(static_cast<size_t>(3 * F), 0.0);
  const fem::FemData* data = model.data();
  const bool valid = report.valid && data != nullptr && data->J_D.allFinite() && data->gamma.allFinite();
  if (data != nullptr) {
    for (int k = 0; k < F; ++k) {
      for (int a = 0; a < 3; ++a) m->x_f[static_cast<size_t>(3 * k + a)] = model.x_f()(a, k);
    }
    PoseToRowMajor(model.X_CG_step(), m->X_CG);
  } else {
    PoseToRowMajor(Eigen::Isometry3d::Identity(), m->X_CG);
  }
  if (valid) {
    const bool with_js = report.has_J_S;
    for (int r = 0; r < 3 * F; ++r) {
      m->gamma[static_cast<size_t>(r)] = data->gamma(r);
      for (int c = 0; c < 6; ++c) {
        m->J_D[static_cast<size_t>(r)][static_cast<size_t>(c)] = data->J_D(r, c);
        if (with_js) m->J_S[static_cast<size_t>(r)][static_cast<size_t>(c)] = data->J_S(r, c);
      }
    }
  }
  m->h = model.h();
  m->status = StatusToWire(report.status);
  m->valid = valid;
  m->tracking_residual = report.residual;
  m->n_inverted = report.n_inverted;
  m->step_time = step_time;
}

void FemStateToMessage(const TrackedModel& model, bool with_tets, fem_state_t* m) {
  const fem::FemData* data = model.data();
  m->header.frame = "C";
  m->step = model.steps();
  const int n = data != nullptr ? static_cast<int>(data->x.cols()) : 0;
  m->n_nodes = n;
  m->n3 = 3 * n;
  m->x.resize(static_cast<size_t>(3 * n));
  m->v.resize(static_cast<size_t>(3 * n));
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      m->x[static_cast<size_t>(3 * i + a)] = static_cast<float>(data->x(a, i));
      m->v[static_cast<size_t>(3 * i + a)] = static_cast<float>(data->v(a, i));
    }
  }
  const fem::TetMesh& mesh = model.object().mesh;
  m->n_tets = with_tets ? mesh.num_tets() : 0;
  m->n4 = 4 * m->n_tets;
  m->tets.clear();
  if (with_tets) {
    for (int t = 0; t < mesh.num_tets(); ++t) {
      for (int k = 0; k < 4; ++k) m->tets.push_back(mesh.tets(k, t));
    }
  }
}

}  // namespace femservo

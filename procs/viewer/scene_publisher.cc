#include "procs/viewer/scene_publisher.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "procs/viewer/foxglove_messages.h"
#include "procs/viewer/scene_geometry.h"

namespace femservo::viewer {
namespace {

constexpr double kTruthPeriod = 0.2;  // s: the ghost is a large triangle list, 5 Hz is enough

const char* ControlState(int8_t s) {
  static const char* kNames[] = {"idle", "running", "converged", "done", "stopped"};
  return (s >= 0 && s <= 4) ? kNames[s] : "unknown";
}
const char* ModelStatus(int8_t s) {
  static const char* kNames[] = {"tracked", "untracked", "recovered", "invalid"};
  return (s >= 0 && s <= 3) ? kNames[s] : "unknown";
}
const char* RobotMode(int8_t m) {
  static const char* kNames[] = {"idle", "armed", "running", "stopping", "fault"};
  return (m >= 0 && m <= 4) ? kNames[m] : "unknown";
}

std::array<double, 3> At(const std::vector<double>& v, size_t i) { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

// p' = X_now X_first^-1 p, both row-major 4x4.
std::array<double, 3> CarryRigidly(const double* X_now, const double* X_first, const float* p) {
  const std::array<double, 16> T = ComposeWithInverse(X_now, X_first);
  std::array<double, 3> out{};
  for (int r = 0; r < 3; ++r) out[r] = T[4 * r] * p[0] + T[4 * r + 1] * p[1] + T[4 * r + 2] * p[2] + T[4 * r + 3];
  return out;
}

}  // namespace

ScenePublisher::ScenePublisher(const ViewerConfig& config, FoxgloveServer& server) : config_(config), server_(server) {
  auto add = [&](const char* topic, const char* schema, bool latched = false) {
    return server_.AddChannel(topic, schema, JsonSchema(schema), latched);
  };
  topology_ = add("/femservo/mesh/topology", "femservo.MeshTopology", true);
  nodes_ = add("/femservo/mesh/nodes", "foxglove.PointCloud");
  mesh_ = add("/femservo/mesh", "foxglove.SceneUpdate");
  cloud_ = add("/femservo/cloud", "foxglove.PointCloud");
  features_ = add("/femservo/features", "foxglove.SceneUpdate");
  frames_ = add("/femservo/frames", "foxglove.SceneUpdate");
  truth_ = add("/femservo/truth", "foxglove.SceneUpdate");
  tf_bc_ = add("/femservo/tf/X_BC", "foxglove.FrameTransform");
  tf_cg_ = add("/femservo/tf/X_CG", "foxglove.FrameTransform");
  status_ = add("/femservo/status", "femservo.ServoStatus");
}

void ScenePublisher::Reset() {
  rest_x_.clear();
  rest_X_CG_.clear();
  cloud_xyz_.clear();
  last_truth_utime_ = 0;
}

void ScenePublisher::Send(uint32_t channel, int64_t utime, const std::string& payload) {
  server_.Publish(channel, static_cast<uint64_t>(std::max<int64_t>(utime, 0)) * 1000, payload);
  ++published_;
}

int ScenePublisher::Publish(const InputSnapshot& s, int64_t rejected, int64_t dropped) {
  published_ = 0;
  if (s.cloud.changed) {
    const point_cloud_t& c = *s.cloud.msg;
    const int k = DecimationStride(c.n, config_.cloud_max_points);
    cloud_xyz_.clear();
    for (int i = 0; i < c.n; i += k) cloud_xyz_.insert(cloud_xyz_.end(), &c.xyz[3 * i], &c.xyz[3 * i] + 3);
    Send(cloud_, c.header.utime, PointCloudJson(c.header.utime, "C", {"x", "y", "z"}, cloud_xyz_).dump());
  }
  PublishMesh(s);
  if (s.features.changed || s.model.changed || s.task.changed || s.status.changed) PublishFeatures(s);
  if (s.robot.changed || s.model.changed) PublishFrames(s);
  PublishTruth(s);
  if (s.status.changed || s.model.changed || s.robot.changed) PublishStatus(s, rejected, dropped);
  return published_;
}

void ScenePublisher::PublishMesh(const InputSnapshot& s) {
  if (s.surface_changed && s.surface) {
    const std::vector<int32_t>& tri = *s.surface;
    Send(topology_, s.fem.msg ? s.fem.msg->header.utime : 0,
         json{{"timestamp", TimeJson(s.fem.msg ? s.fem.msg->header.utime : 0)},
              {"frame_id", "C"},
              {"n_nodes", s.surface_nodes},
              {"n_triangles", tri.size() / 3},
              {"triangles", Base64(tri.data(), tri.size() * sizeof(int32_t))}}
             .dump());
  }
  if (!s.fem.changed) return;
  const fem_state_t& f = *s.fem.msg;
  const double* X_CG = s.model.msg ? s.model.msg->X_CG : (s.robot.msg ? s.robot.msg->X_CG : nullptr);
  if (rest_x_.size() != f.x.size()) {
    rest_x_ = f.x;
    rest_X_CG_.assign(X_CG ? X_CG : nullptr, X_CG ? X_CG + 16 : nullptr);
  }
  std::vector<char> on_surface(static_cast<size_t>(f.n_nodes), 0);
  if (s.surface && s.surface_nodes == f.n_nodes) {
    for (int32_t i : *s.surface) on_surface[static_cast<size_t>(i)] = 1;
  }
  std::vector<float> values;
  values.reserve(5 * static_cast<size_t>(f.n_nodes));
  for (int i = 0; i < f.n_nodes; ++i) {
    const float* p = &f.x[3 * static_cast<size_t>(i)];
    std::array<double, 3> rest{rest_x_[3 * i], rest_x_[3 * i + 1], rest_x_[3 * i + 2]};
    if (X_CG && rest_X_CG_.size() == 16) rest = CarryRigidly(X_CG, rest_X_CG_.data(), &rest_x_[3 * i]);
    const double disp = std::sqrt((p[0] - rest[0]) * (p[0] - rest[0]) + (p[1] - rest[1]) * (p[1] - rest[1]) +
                                  (p[2] - rest[2]) * (p[2] - rest[2]));
    double residual = 0;
    if (on_surface[static_cast<size_t>(i)] && !cloud_xyz_.empty()) {
      double best = std::numeric_limits<double>::infinity();
      for (size_t j = 0; j + 2 < cloud_xyz_.size(); j += 3) {
        const double dx = p[0] - cloud_xyz_[j], dy = p[1] - cloud_xyz_[j + 1], dz = p[2] - cloud_xyz_[j + 2];
        best = std::min(best, dx * dx + dy * dy + dz * dz);
      }
      residual = std::sqrt(best);
    }
    values.insert(values.end(), {p[0], p[1], p[2], static_cast<float>(disp), static_cast<float>(residual)});
  }
  Send(nodes_, f.header.utime,
       PointCloudJson(f.header.utime, "C", {"x", "y", "z", "displacement", "residual"}, values).dump());
  if (s.surface && s.surface_nodes == f.n_nodes && server_.HasSubscribers(mesh_)) {
    json e = EntityJson(f.header.utime, "C", "mesh");
    e["triangles"].push_back(TriangleListJson(f.x, *s.surface, ColorJson(0.55, 0.65, 0.9, 0.8)));
    Send(mesh_, f.header.utime, SceneUpdateJson({e}).dump());
  }
}

void ScenePublisher::PublishFeatures(const InputSnapshot& s) {
  const int64_t t = s.features.msg ? s.features.msg->header.utime : 0;
  json measured = EntityJson(t, "C", "features/measured");
  json model = EntityJson(t, "C", "features/model");
  json targets = EntityJson(t, "C", "features/targets");
  json errors = EntityJson(t, "C", "features/errors");
  const json green = ColorJson(0.1, 0.85, 0.2, 1), blue = ColorJson(0.2, 0.4, 1, 1), red = ColorJson(1, 0.15, 0.1, 1),
             yellow = ColorJson(1, 0.85, 0.1, 1);
  if (s.features.msg) {
    const feature_points_t& m = *s.features.msg;
    for (int i = 0; i < m.n; ++i) {
      if (m.valid[i]) measured["spheres"].push_back(SphereJson(At(m.p_C, i), 0.008, green));
    }
  }
  if (s.model.msg) {
    const deformation_model_t& m = *s.model.msg;
    for (int i = 0; i < m.n_features; ++i) model["spheres"].push_back(SphereJson(At(m.x_f, i), 0.006, blue));
  }
  if (s.task.msg) {
    const task_t& task = *s.task.msg;
    const int step =
        s.status.msg && s.status.msg->task_id == task.task_id ? std::clamp(s.status.msg->step, 0, task.n_steps - 1) : 0;
    for (int i = 0; i < task.n_features; ++i) {
      const std::array<double, 3> target = At(task.targets_C, static_cast<size_t>(step * task.n_features + i));
      targets["spheres"].push_back(SphereJson(target, 0.008, red));
      // The error vector, from where the feature is (measured, else the model's) to its target.
      std::optional<std::array<double, 3>> from;
      if (s.features.msg) {
        const feature_points_t& m = *s.features.msg;
        for (int j = 0; j < m.n; ++j) {
          if (m.ids[j] == task.feature_ids[i] && m.valid[j]) from = At(m.p_C, j);
        }
      }
      if (!from && s.model.msg) {
        const deformation_model_t& m = *s.model.msg;
        for (int j = 0; j < m.n_features; ++j) {
          if (m.feature_ids[j] == task.feature_ids[i]) from = At(m.x_f, j);
        }
      }
      if (from) errors["arrows"].push_back(ArrowJson(*from, target, 0.002, yellow));
    }
  }
  Send(features_, t, SceneUpdateJson({measured, model, targets, errors}).dump());
}

void ScenePublisher::PublishFrames(const InputSnapshot& s) {
  const double* X_CG = s.robot.msg ? s.robot.msg->X_CG : (s.model.msg ? s.model.msg->X_CG : nullptr);
  const int64_t t = s.robot.msg ? s.robot.msg->header.utime : s.model.msg->header.utime;
  json gripper = EntityJson(t, "C", "frames/gripper");
  if (X_CG) {
    const std::array<double, 3> o{X_CG[3], X_CG[7], X_CG[11]};
    const double L = 0.05;
    const json colors[3] = {ColorJson(1, 0, 0, 1), ColorJson(0, 0.8, 0, 1), ColorJson(0, 0.3, 1, 1)};
    for (int k = 0; k < 3; ++k) {
      const std::array<double, 3> tip{o[0] + L * X_CG[k], o[1] + L * X_CG[4 + k], o[2] + L * X_CG[8 + k]};
      gripper["arrows"].push_back(ArrowJson(o, tip, 0.003, colors[k]));
    }
  }
  json camera = EntityJson(t, "C", "frames/camera");
  const double d = config_.frustum_depth, w = d * std::tan(config_.frustum_hfov / 2), h = 0.75 * w;
  const std::array<double, 3> o{0, 0, 0}, c1{-w, -h, d}, c2{w, -h, d}, c3{w, h, d}, c4{-w, h, d};
  camera["lines"].push_back(
      LineListJson({o, c1, o, c2, o, c3, o, c4, c1, c2, c2, c3, c3, c4, c4, c1}, 2, ColorJson(0.8, 0.8, 0.8, 1)));
  Send(frames_, t, SceneUpdateJson({gripper, camera}).dump());
  if (s.robot.msg) {
    const robot_state_t& r = *s.robot.msg;
    const std::array<double, 16> X_BC = ComposeWithInverse(r.X_BG, r.X_CG);
    Send(tf_bc_, t, FrameTransformJson(t, "B", "C", PoseFromRowMajor(X_BC.data())).dump());
  }
  if (X_CG) Send(tf_cg_, t, FrameTransformJson(t, "C", "G", PoseFromRowMajor(X_CG)).dump());
}

void ScenePublisher::PublishTruth(const InputSnapshot& s) {
  if (!s.truth.changed || !server_.HasSubscribers(truth_)) return;
  const sim_object_truth_t& m = *s.truth.msg;
  if (m.header.utime - last_truth_utime_ < static_cast<int64_t>(kTruthPeriod * 1e6) &&
      m.header.utime >= last_truth_utime_)
    return;
  last_truth_utime_ = m.header.utime;
  json e = EntityJson(m.header.utime, "C", "truth");
  e["triangles"].push_back(TriangleListJson(m.vertices, m.triangles, ColorJson(0.9, 0.9, 0.9, 0.25)));
  Send(truth_, m.header.utime, SceneUpdateJson({e}).dump());
}

void ScenePublisher::PublishStatus(const InputSnapshot& s, int64_t rejected, int64_t dropped) {
  json j;
  int64_t t = 0;
  if (s.status.msg) {
    const control_status_t& c = *s.status.msg;
    t = c.header.utime;
    j["task_id"] = c.task_id;
    j["step"] = c.step;
    j["state"] = ControlState(c.state);
    j["reason"] = c.reason;
    j["error"] = c.error;
    j["error_norm"] = c.error_norm;
    j["V_G_C"] = std::vector<double>(c.V_G_C, c.V_G_C + 6);
    j["law"] = c.law;
  } else {
    j["state"] = "no CONTROL_STATUS";
    j["error"] = json::array();
    j["V_G_C"] = json::array();
  }
  j["feature_ids"] = s.task.msg ? json(s.task.msg->feature_ids) : json::array();
  if (s.model.msg) {
    j["model_status"] = ModelStatus(s.model.msg->status);
    j["model_valid"] = s.model.msg->valid != 0;
    j["tracking_residual"] = s.model.msg->tracking_residual;
    if (t == 0) t = s.model.msg->header.utime;
  }
  if (s.robot.msg) {
    j["robot_mode"] = RobotMode(s.robot.msg->mode);
    j["robot_fault"] = s.robot.msg->fault;
    if (t == 0) t = s.robot.msg->header.utime;
  }
  j["t"] = static_cast<double>(t) * 1e-6;
  j["viewer_rejected"] = rejected;
  j["viewer_dropped"] = dropped;
  Send(status_, t, j.dump());
}

}  // namespace femservo::viewer

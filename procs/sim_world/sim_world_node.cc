#include "procs/sim_world/sim_world_node.h"

#include "fem_server/mesh/surface.h"
#include "fem_server/physics/fem_step.h"
#include "fem_server/physics/gripper_motion.h"
#include "femservo/heartbeat_t.hpp"
#include "procs/runtime/channels.h"
#include "procs/runtime/config_eigen.h"

namespace femservo {

SimWorldNode::SimWorldNode(const SimWorldConfig& config, ProcessContext& ctx) : config_(config), ctx_(ctx) {
  object_ = LoadObject(config.object);
  fem::FemParams params = config.object.params;
  params.time_step = config.physics_step;
  params.gravity_W = Eigen::Vector3d(0.0, 0.0, -9.81);  // W = B
  model_ = std::make_unique<fem::FemModel>(object_.mesh, params, object_.partition);
  data_ = std::make_unique<fem::FemData>(*model_);
  surface_ = fem::ExtractSurface(object_.mesh);
  surface_index_.assign(static_cast<size_t>(object_.mesh.num_nodes()), -1);
  for (size_t i = 0; i < surface_.surface_nodes.size(); ++i) surface_index_[surface_.surface_nodes[i]] = static_cast<int>(i);
  truth_.header.frame = "C";
  truth_.n_vertices = static_cast<int32_t>(surface_.surface_nodes.size());
  truth_.n3 = 3 * truth_.n_vertices;
  truth_.vertices.resize(static_cast<size_t>(truth_.n3));
  truth_.n_triangles = static_cast<int32_t>(surface_.triangles.cols());
  truth_.n_tri3 = 3 * truth_.n_triangles;
  for (int t = 0; t < truth_.n_triangles; ++t) {
    for (int k = 0; k < 3; ++k) truth_.triangles.push_back(surface_index_[surface_.triangles(k, t)]);
  }
  truth_.n_markers = static_cast<int32_t>(object_.feature_ids.size());
  truth_.marker_ids = object_.feature_ids;
  truth_.nm3 = 3 * truth_.n_markers;
  truth_.markers_C.resize(static_cast<size_t>(truth_.nm3));
  truth_.marker_normals_C.resize(static_cast<size_t>(truth_.nm3));
  truth_.marker_size = config.marker_size;
  spdlog::info("true object: {} ({} nodes, {} tets, E {} Pa), step {} s", config.object.mesh, model_->num_nodes(),
               model_->num_tets(), params.young_modulus, params.time_step);
}

void SimWorldNode::Subscribe() {
  ctx_.node.Subscribe<robot_state_t>(channels::kRobotState, [this](const robot_state_t& m, const RxInfo&) {
    std::lock_guard<std::mutex> lock(mutex_);
    X_BG_in_ = PoseFromRowMajor(m.X_BG);
    X_CG_in_ = PoseFromRowMajor(m.X_CG);
    robot_received_ = ctx_.clock.NowSeconds();
  });
}

void SimWorldNode::Tick(double now, double dt) {
  Eigen::Isometry3d X_BG, X_CG;
  double received;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    X_BG = X_BG_in_;
    X_CG = X_CG_in_;
    received = robot_received_;
  }
  if (received < 0.0) {
    ctx_.health.SetDetail("waiting for ROBOT_STATE");
    return;
  }
  if (!placed_) {
    fem::SetRestState(*model_, X_BG * config_.object.X_GM, data_.get());
    fem::AttachGripper(*model_, X_BG, data_.get());
    placed_ = true;
    next_truth_ = now;
  }
  const bool robot_fresh = now - received <= config_.robot_state_timeout;
  ctx_.health.state.store(robot_fresh ? heartbeat_t::STATE_RUNNING : heartbeat_t::STATE_DEGRADED);
  ctx_.health.SetDetail(robot_fresh ? "" : "ROBOT_STATE stale: gripper held still");
  // The gripper goes where the robot is, over one physics step.
  const double h = model_->params().time_step;
  fem::GripperMotion motion;
  motion.X_WG_next = X_BG;
  motion.V_WG = fem::TwistBetween(data_->X_WG, X_BG, h);
  if (!fem::Step(*model_, motion, data_.get()) || !data_->x.allFinite()) {
    ++failures_;
    spdlog::error("true object step failed ({} so far): back to rest at the gripper", failures_);
    fem::SetRestState(*model_, X_BG * config_.object.X_GM, data_.get());
    fem::AttachGripper(*model_, X_BG, data_.get());
  }
  if (++steps_ % 250 == 0) {
    spdlog::debug("step {}: max |v| {:.4f} m/s, node 0 at ({:.4f}, {:.4f}, {:.4f}) in B", steps_,
                  data_->v.colwise().norm().maxCoeff(), data_->x(0, 0), data_->x(1, 0), data_->x(2, 0));
  }
  if (now >= next_truth_) {
    next_truth_ += 1.0 / config_.truth_rate;
    if (next_truth_ < now) next_truth_ = now + 1.0 / config_.truth_rate;
    PublishTruth(X_CG * X_BG.inverse());
  }
  (void)dt;
}

void SimWorldNode::PublishTruth(const Eigen::Isometry3d& X_CB) {
  const Eigen::Matrix3Xd p_CN = X_CB * data_->x;  // every node in C
  for (size_t i = 0; i < surface_.surface_nodes.size(); ++i) {
    const Eigen::Vector3d p = p_CN.col(surface_.surface_nodes[i]);
    for (int k = 0; k < 3; ++k) truth_.vertices[3 * i + static_cast<size_t>(k)] = static_cast<float>(p(k));
  }
  const Eigen::Matrix3Xd normals = fem::VertexNormals(p_CN, surface_);
  for (size_t m = 0; m < object_.feature_nodes.size(); ++m) {
    const int node = object_.feature_nodes[m];
    for (int k = 0; k < 3; ++k) {
      truth_.markers_C[3 * m + static_cast<size_t>(k)] = p_CN(k, node);
      truth_.marker_normals_C[3 * m + static_cast<size_t>(k)] = normals(k, node);
    }
  }
  truth_.header.utime = ctx_.clock.NowUtime();
  truth_.header.seq++;
  ctx_.node.Publish(channels::kSimObjectTruth, truth_);
}

}  // namespace femservo

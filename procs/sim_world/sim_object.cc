#include "procs/sim_world/sim_object.h"

#include "fem_server/mesh/surface.h"
#include "fem_server/physics/fem_step.h"
#include "fem_server/physics/gripper_motion.h"

namespace femservo {

SimObject::SimObject(const SimWorldConfig& config) : config_(config), object_(LoadObject(config.object)) {
  fem::FemParams params = config.object.params;
  params.time_step = config.physics_step;
  params.gravity_W = Eigen::Vector3d(0.0, 0.0, -9.81);  // W = B
  model_ = std::make_unique<fem::FemModel>(object_.mesh, params, object_.partition);
  data_ = std::make_unique<fem::FemData>(*model_);
  surface_ = fem::ExtractSurface(object_.mesh);
  std::vector<int> surface_index(static_cast<size_t>(object_.mesh.num_nodes()), -1);
  for (size_t i = 0; i < surface_.surface_nodes.size(); ++i) surface_index[surface_.surface_nodes[i]] = static_cast<int>(i);
  truth_.mesh.vertices_C.resize(surface_.surface_nodes.size());
  truth_.mesh.triangles.resize(static_cast<size_t>(surface_.triangles.cols()));
  for (Eigen::Index t = 0; t < surface_.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k)
      truth_.mesh.triangles[static_cast<size_t>(t)](k) = surface_index[surface_.triangles(k, t)];
  }
  truth_.markers.resize(object_.feature_ids.size());
  for (size_t m = 0; m < truth_.markers.size(); ++m) truth_.markers[m].id = object_.feature_ids[m];
  truth_.marker_size = config.marker_size;
}

void SimObject::Place(const Eigen::Isometry3d& X_BG) {
  fem::SetRestState(*model_, X_BG * config_.object.X_GM, data_.get());
  fem::AttachGripper(*model_, X_BG, data_.get());
  placed_ = true;
}

bool SimObject::Step(const Eigen::Isometry3d& X_BG) {
  if (!placed_) Place(X_BG);
  const double h = model_->params().time_step;
  fem::GripperMotion motion;
  motion.X_WG_next = X_BG;
  motion.V_WG = fem::TwistBetween(data_->X_WG, X_BG, h);
  if (fem::Simulate(*model_, motion, data_.get()) && data_->x.allFinite()) return true;
  ++failures_;
  Place(X_BG);
  return false;
}

void SimObject::Push(const Eigen::Vector3d& p_B, const Eigen::Vector3d& force_B, double radius) {
  data_->f_ext.setZero();
  int count = 0;
  for (int i = 0; i < model_->num_nodes(); ++i) count += (data_->x.col(i) - p_B).norm() <= radius ? 1 : 0;
  if (count == 0) return;
  for (int i = 0; i < model_->num_nodes(); ++i) {
    if ((data_->x.col(i) - p_B).norm() <= radius) data_->f_ext.col(i) = force_B / count;
  }
}

void SimObject::ClearPush() { data_->f_ext.setZero(); }

bool SimObject::FeatureB(int id, Eigen::Vector3d* p_B) const {
  for (size_t k = 0; k < object_.feature_ids.size(); ++k) {
    if (object_.feature_ids[k] == id) {
      *p_B = data_->x.col(object_.feature_nodes[k]);
      return true;
    }
  }
  return false;
}

const perception::SceneTruth& SimObject::Truth(const Eigen::Isometry3d& X_CB) {
  const Eigen::Matrix3Xd p_CN = X_CB * data_->x;
  for (size_t i = 0; i < surface_.surface_nodes.size(); ++i) {
    truth_.mesh.vertices_C[i] = p_CN.col(surface_.surface_nodes[i]).cast<float>();
  }
  const Eigen::Matrix3Xd normals = fem::VertexNormals(p_CN, surface_);
  for (size_t m = 0; m < object_.feature_nodes.size(); ++m) {
    const int node = object_.feature_nodes[m];
    truth_.markers[m].p_CM = p_CN.col(node);
    truth_.markers[m].n_C = normals.col(node);
  }
  return truth_;
}

}  // namespace femservo

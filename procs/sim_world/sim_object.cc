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
  truth_.header.frame = "C";
  truth_.n_vertices = static_cast<int32_t>(surface_.surface_nodes.size());
  truth_.n3 = 3 * truth_.n_vertices;
  truth_.vertices.resize(static_cast<size_t>(truth_.n3));
  truth_.n_triangles = static_cast<int32_t>(surface_.triangles.cols());
  truth_.n_tri3 = 3 * truth_.n_triangles;
  for (int t = 0; t < truth_.n_triangles; ++t) {
    for (int k = 0; k < 3; ++k) truth_.triangles.push_back(surface_index[surface_.triangles(k, t)]);
  }
  truth_.n_markers = static_cast<int32_t>(object_.feature_ids.size());
  truth_.marker_ids = object_.feature_ids;
  truth_.nm3 = 3 * truth_.n_markers;
  truth_.markers_C.resize(static_cast<size_t>(truth_.nm3));
  truth_.marker_normals_C.resize(static_cast<size_t>(truth_.nm3));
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

const sim_object_truth_t& SimObject::Truth(const Eigen::Isometry3d& X_CB) {
  const Eigen::Matrix3Xd p_CN = X_CB * data_->x;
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
  return truth_;
}

}  // namespace femservo

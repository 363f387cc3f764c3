#pragma once
/// @file
/// The true object of the simulation, without LCM: a FEM of the object in
/// the robot base frame B (gravity -z_B), its gripper-held nodes moved with
/// X_BG, and its surface and markers in the camera frame C as a
/// perception::SceneTruth (what the simulated camera renders; sim_world
/// publishes it as SIM_OBJECT_TRUTH). Used by the sim_world process and by
/// the in-process closed-loop simulator, so both run the same physics.

#include <memory>

#include <Eigen/Geometry>

#include "fem_server/mesh/tet_mesh.h"
#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"
#include "perception/scene_truth.h"
#include "procs/sim_world/sim_world_config.h"

namespace femservo {

class SimObject {
 public:
  /// Loads the object (throws ConfigError for a bad mesh or group).
  explicit SimObject(const SimWorldConfig& config);
  /// Puts the object at rest in the gripper at X_BG.
  void Place(const Eigen::Isometry3d& X_BG);
  /// One physics step (physics_step s) with the gripper going to X_BG.
  /// Returns false if the step failed; the object is then put back at rest
  /// in the gripper.
  bool Step(const Eigen::Isometry3d& X_BG);
  /// Applies an external force (N, in B) spread over the nodes within
  /// `radius` (m) of p_B until the next ClearPush (a disturbance push).
  void Push(const Eigen::Vector3d& p_B, const Eigen::Vector3d& force_B, double radius);
  void ClearPush();
  /// Position (in B) of the feature with marker id `id`; false if none.
  bool FeatureB(int id, Eigen::Vector3d* p_B) const;
  /// The surface and markers in C (X_CB: base in camera); valid until the
  /// next call.
  const perception::SceneTruth& Truth(const Eigen::Isometry3d& X_CB);
  bool placed() const { return placed_; }
  int64_t failures() const { return failures_; }
  const fem::FemModel& model() const { return *model_; }
  const fem::FemData& data() const { return *data_; }
  const LoadedObject& object() const { return object_; }

 private:
  SimWorldConfig config_;
  LoadedObject object_;
  std::unique_ptr<fem::FemModel> model_;
  std::unique_ptr<fem::FemData> data_;
  fem::SurfaceMesh surface_;
  bool placed_ = false;
  int64_t failures_ = 0;
  perception::SceneTruth truth_;
};

}  // namespace femservo

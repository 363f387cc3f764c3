#pragma once
/// @file
/// The model fem_server keeps aligned with the object (paper III-B): the FEM
/// of the object in the camera frame C, its manipulated nodes moved with the
/// gripper pose from ROBOT_STATE, its visible surface pulled toward the
/// segmented cloud, stepped once per h (eq. 12-18), giving J_D and gamma
/// (eq. 21-25) and J_S (eq. 11). No LCM here: the node feeds it samples.
///
/// Phases: waiting for the first ROBOT_STATE (it gives gravity in C, as
/// X_CB = X_CG X_BG^-1), aligning (the model hangs from the gripper and is
/// moved rigidly onto the cloud by ICP, then re-attached where it is), then
/// running. A step that produces a non-finite or exploding state is undone
/// (the last good state is restored and the step reported RECOVERED); three
/// in a row put the model back at rest in the gripper.

#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "fem_server/mesh/tet_mesh.h"
#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"
#include "fem_server/physics/gripper_motion.h"
#include "fem_server/tracking/point_cloud_tracker.h"
#include "fem_server/tracking/rigid_alignment.h"
#include "procs/fem_server/fem_server_config.h"

namespace femservo {

/// The newest ROBOT_STATE, as the model uses it.
struct RobotSample {
  Eigen::Isometry3d X_CG = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 1> V_G_C = Eigen::Matrix<double, 6, 1>::Zero();  ///< v (m/s), w (rad/s) in C
  int64_t seq = -1;
  int64_t utime = 0;      ///< sender stamp, us
  double received = -1;  ///< s, receipt on this process's clock; < 0: none yet
};

/// The newest accepted OBJECT_CLOUD.
struct CloudSample {
  Eigen::Matrix3Xf p_CY;  ///< m, in C
  int64_t seq = -1;
  int64_t utime = 0;      ///< sender stamp (exposure of the source frame), us
  double received = -1;  ///< s, receipt on this process's clock; < 0: none yet
};

enum class ModelPhase { kWaitingForRobot, kAligning, kRunning };

/// How far the model can be trusted after a step (DEFORMATION_MODEL's
/// status on the wire, fem_server_translators.h).
enum class ModelStatus {
  kTracked,    ///< fitted to a recent OBJECT_CLOUD
  kUntracked,  ///< no recent cloud: the model runs open loop on ROBOT_STATE alone
  kRecovered,  ///< fell back to the last good state this step
  kInvalid,    ///< do not use (J_D not available)
};

/// What one step did.
struct StepReport {
  ModelStatus status = ModelStatus::kInvalid;
  bool valid = false;       ///< J_D, gamma (and J_S) finite and current; the robot state fresh
  bool has_J_S = false;     ///< J_S computed (compute_J_S, and K's free block definite)
  bool used_cloud = false;  ///< tracking forces from a cloud this step
  int64_t cloud_seq = -1;
  int64_t cloud_utime = 0;
  double residual = 0;      ///< m, tracking residual (0 without a cloud)
  int n_inverted = 0;
  double state_lead = 0;    ///< s: the model describes the state at now + state_lead
  std::string event;        ///< something to log ("" most steps)
};

class TrackedModel {
 public:
  /// Loads the object (throws ConfigError for a bad mesh or group).
  explicit TrackedModel(const FemServerConfig& config);

  /// One step at `now` (s, the process clock) with the newest robot sample
  /// and the newest accepted cloud (nullptr: none).
  const StepReport& Step(double now, const RobotSample& robot, const CloudSample* cloud);

  /// Where the step at `now` will move the gripper: the newest robot pose
  /// carried by its twist to now + h, or the model's own pose when that
  /// sample is stale (the robot's pose before the model exists). The
  /// tracking springs pull the step's end state (backward Euler), so a cloud
  /// moved with the gripper belongs there, not at the robot's last pose.
  Eigen::Isometry3d GripperPoseAfterStep(double now, const RobotSample& robot) const;

  ModelPhase phase() const { return phase_; }
  double h() const { return 1.0 / config_.rate; }
  const LoadedObject& object() const { return object_; }
  const fem::SurfaceMesh& surface() const { return surface_; }
  /// The model and its data; null before the first ROBOT_STATE.
  const fem::FemModel* model() const { return model_.get(); }
  const fem::FemData* data() const { return data_.get(); }
  /// The feature positions (3 x F, m, in C) and gripper pose at the start of
  /// the last step: the state J_D, gamma and J_S were linearised at.
  const Eigen::Matrix3Xd& x_f() const { return x_f_; }
  const Eigen::Isometry3d& X_CG_step() const { return X_CG_step_; }
  /// The mesh rest frame in the gripper, as aligned.
  const Eigen::Isometry3d& X_GM() const { return X_GM_; }
  const fem::TrackingStats& tracking_stats() const { return tracker_->output().stats; }
  int64_t steps() const { return steps_; }
  int64_t recoveries() const { return recoveries_; }
  int64_t resets() const { return resets_; }

 private:
  void Build(const RobotSample& robot);
  void PlaceAtGripper(const Eigen::Isometry3d& X_CG);
  void StepAligning(double now, const RobotSample& robot, const CloudSample* cloud);
  void StepRunning(double now, const RobotSample& robot, const CloudSample* cloud);
  /// Gripper motion over the next step toward the pose the robot will have at now + h.
  fem::GripperMotion MotionToward(double now, const RobotSample& robot, bool robot_fresh) const;
  bool AdvanceOneStep(const fem::GripperMotion& motion);
  /// The tracking springs for the step toward `motion`'s pose (none without a fresh cloud).
  void ApplyTracking(const CloudSample* cloud, double now, const fem::GripperMotion& motion);
  bool StateIsGood() const;
  bool LinearizeObject();
  void SaveGood();

  FemServerConfig config_;
  LoadedObject object_;
  fem::SurfaceMesh surface_;
  std::unique_ptr<fem::FemModel> model_;
  std::unique_ptr<fem::FemData> data_;
  std::unique_ptr<fem::PointCloudTracker> tracker_;
  std::unique_ptr<fem::RigidAligner> aligner_;
  Eigen::Isometry3d X_GM_;
  Eigen::Matrix3Xd x_f_;
  Eigen::VectorXd tracked_gamma_;
  Eigen::Matrix3Xd spring_forces_;  // the tracking springs' forces of the last step (gamma_from: held)
  Eigen::Matrix3Xd spring_stiffness_;  // their 3x3 stiffness block per node (3 x 3N)
  Eigen::Matrix3Xd spring_x_;         // the state they were computed at
  Eigen::Matrix3Xd relative_velocity_;  // the nodes' velocity relative to the gripper's rigid motion, which the tracker damps
  Eigen::Isometry3d X_CG_step_ = Eigen::Isometry3d::Identity();
  ModelPhase phase_ = ModelPhase::kWaitingForRobot;
  double align_start_ = 0;
  int aligned_steps_ = 0;
  double last_cloud_used_ = -1;
  StepReport report_;
  // The last good state, restored when a step fails.
  Eigen::Matrix3Xd good_x_, good_v_, good_p_GP_;
  Eigen::Isometry3d good_X_WG_ = Eigen::Isometry3d::Identity();
  int consecutive_failures_ = 0;
  int64_t steps_ = 0;
  int64_t recoveries_ = 0;
  int64_t resets_ = 0;
};

}  // namespace femservo

#include "procs/fem_server/tracked_model.h"

#include <algorithm>
#include <cmath>

#include "fem_server/mesh/surface.h"
#include "fem_server/physics/fem_step.h"
#include "fem_server/physics/gripper_motion.h"

namespace femservo {
namespace {

constexpr int kFailuresBeforeReset = 3;
constexpr double kMaxLead = 0.1;
constexpr int kSettledAlignmentSteps = 5;  // steps of ICP moving the model < 1 mm  // s: the gripper pose is extrapolated at most this far

bool Fresh(double now, double received, double timeout) { return received >= 0 && now - received <= timeout; }

}  // namespace

TrackedModel::TrackedModel(const FemServerConfig& config)
    : config_(config), object_(LoadObject(config.object)), X_GM_(config.object.X_GM) {
  surface_ = fem::ExtractSurface(object_.mesh);
  tracker_ = std::make_unique<fem::PointCloudTracker>(object_.mesh.num_nodes(), surface_, config.tracking);
  aligner_ = std::make_unique<fem::RigidAligner>(object_.mesh.num_nodes(), surface_, config.alignment.icp);
}

void TrackedModel::Build(const RobotSample& robot) {
  fem::FemParams params = config_.object.params;
  params.time_step = h();
  // Gravity is -z of the robot base B; the model lives in C.
  const Eigen::Isometry3d X_CB = robot.X_CG * robot.X_BG.inverse();
  params.gravity_W = X_CB.linear() * Eigen::Vector3d(0.0, 0.0, -9.81);
  model_ = std::make_unique<fem::FemModel>(object_.mesh, params, object_.partition);
  data_ = std::make_unique<fem::FemData>(*model_, config_.threads);
  x_f_.setZero(3, static_cast<Eigen::Index>(object_.feature_nodes.size()));
  PlaceAtGripper(robot.X_CG);
}

void TrackedModel::PlaceAtGripper(const Eigen::Isometry3d& X_CG) {
  data_->X_WG = X_CG;
  fem::SetRestState(*model_, X_CG * X_GM_, data_.get());
  fem::AttachGripper(*model_, X_CG, data_.get());
  data_->f_ext.setZero();
  data_->k_ext.setZero();
  SaveGood();
}

void TrackedModel::SaveGood() {
  good_x_ = data_->x;
  good_v_ = data_->v;
  good_p_GP_ = data_->p_GP;
  good_X_WG_ = data_->X_WG;
}

const StepReport& TrackedModel::Step(double now, const RobotSample& robot, const CloudSample* cloud) {
  report_ = StepReport{};
  report_.status = ModelStatus::kInvalid;
  if (phase_ == ModelPhase::kWaitingForRobot) {
    if (robot.received < 0) return report_;
    Build(robot);
    phase_ = config_.alignment.enabled ? ModelPhase::kAligning : ModelPhase::kRunning;
    align_start_ = now;
    report_.event = config_.alignment.enabled ? "first ROBOT_STATE: model placed at the gripper, aligning to the cloud"
                                              : "first ROBOT_STATE: model placed at the gripper (alignment off)";
  }
  ++steps_;
  if (phase_ == ModelPhase::kAligning) {
    StepAligning(now, robot, cloud);
  } else {
    StepRunning(now, robot, cloud);
  }
  return report_;
}

void TrackedModel::StepAligning(double now, const RobotSample& robot, const CloudSample* cloud) {
  // The model hangs from the gripper and settles under gravity while ICP
  // moves it, rigidly, onto the cloud; the gripper then holds it where it is.
  const bool robot_fresh = Fresh(now, robot.received, config_.robot_state_timeout);
  data_->f_ext.setZero();
  data_->k_ext.setZero();
  if (AdvanceOneStep(MotionToward(now, robot, robot_fresh))) {
    SaveGood();
  } else {
    PlaceAtGripper(robot.X_CG);
  }
  if (cloud != nullptr && Fresh(now, cloud->received, config_.untracked_after)) {
    const fem::RigidAlignmentResult r = aligner_->Align(data_->x, cloud->p_CY);
    report_.cloud_seq = cloud->seq;
    report_.cloud_utime = cloud->utime;
    report_.residual = r.rms_after;
    if (r.ok) {
      // How far the correction moves the model: its largest node displacement
      // (not |translation|, which a small rotation about C's far origin inflates).
      const double moved = (r.X_correction * data_->x - data_->x).colwise().norm().maxCoeff();
      data_->x = r.X_correction * data_->x;
      data_->v = r.X_correction.linear() * data_->v;
      fem::AttachGripper(*model_, data_->X_WG, data_.get());
      X_GM_ = data_->X_WG.inverse() * r.X_correction * data_->X_WG * X_GM_;
      SaveGood();
      // Done when the fit is good, or when ICP has stopped moving the model
      // for a few steps (a truth of another stiffness or a partly seen shape
      // leaves a residual floor above max_rms).
      aligned_steps_ = moved < 1e-3 ? aligned_steps_ + 1 : 0;
      if (moved < 1e-3 && (r.rms_after <= config_.alignment.max_rms || aligned_steps_ >= kSettledAlignmentSteps)) {
        phase_ = ModelPhase::kRunning;
        report_.event = "aligned to the cloud in " + std::to_string(now - align_start_) + " s, residual " +
                        std::to_string(1e3 * r.rms_after) + " mm";
        return;
      }
    }
  }
  if (now - align_start_ > config_.alignment.timeout) {
    phase_ = ModelPhase::kRunning;
    report_.event = "no alignment to the cloud within " + std::to_string(config_.alignment.timeout) +
                    " s: tracking starts from the configured X_GM";
  }
}

void TrackedModel::StepRunning(double now, const RobotSample& robot, const CloudSample* cloud) {
  const bool robot_fresh = Fresh(now, robot.received, config_.robot_state_timeout);
  const fem::GripperMotion motion = MotionToward(now, robot, robot_fresh);
  ApplyTracking(cloud, now, motion);
  const bool ok = AdvanceOneStep(motion);
  if (!ok) {
    ++recoveries_;
    if (++consecutive_failures_ >= kFailuresBeforeReset) {
      ++resets_;
      consecutive_failures_ = 0;
      PlaceAtGripper(robot.X_CG);
      report_.event = "model failed " + std::to_string(kFailuresBeforeReset) +
                      " steps in a row: back at rest in the gripper";
    } else {
      report_.event = "step gave a non-finite or exploding state: last good state restored";
    }
    report_.status = ModelStatus::kRecovered;
    report_.valid = false;
    return;
  }
  consecutive_failures_ = 0;
  if (config_.object_jacobians && !LinearizeObject()) {
    ++recoveries_;
    report_.event = "the object's linearisation at the tracked state failed: this step's model is invalid";
    report_.status = ModelStatus::kRecovered;
    report_.valid = false;
    SaveGood();
    return;
  }
  SaveGood();
  const bool tracked = Fresh(now, last_cloud_used_, config_.untracked_after);
  report_.status = tracked ? ModelStatus::kTracked : ModelStatus::kUntracked;
  report_.valid = robot_fresh;
}

Eigen::Isometry3d TrackedModel::GripperPoseAfterStep(double now, const RobotSample& robot) const {
  if (data_ == nullptr) return robot.X_CG;
  return MotionToward(now, robot, Fresh(now, robot.received, config_.robot_state_timeout)).X_WG_next;
}

fem::GripperMotion TrackedModel::MotionToward(double now, const RobotSample& robot, bool robot_fresh) const {
  fem::GripperMotion motion;
  const double h = this->h();
  if (!robot_fresh) {  // nothing known of the robot: the gripper holds still
    motion.X_WG_next = data_->X_WG;
    return motion;
  }
  const double lead = std::clamp(now + h - robot.received, 0.0, kMaxLead);
  motion.X_WG_next = fem::IntegrateTwist(robot.X_CG, robot.V_G_C, lead).X_WG_next;
  motion.V_WG = fem::TwistBetween(data_->X_WG, motion.X_WG_next, h);
  return motion;
}

void TrackedModel::ApplyTracking(const CloudSample* cloud, double now, const fem::GripperMotion& motion) {
  data_->f_ext.setZero();
  data_->k_ext.setZero();
  spring_forces_.setZero(3, model_->num_nodes());
  spring_stiffness_.setZero(3, 3 * model_->num_nodes());
  spring_x_ = data_->x;
  if (cloud == nullptr || !Fresh(now, cloud->received, config_.untracked_after) || cloud->p_CY.cols() == 0) return;
  const double h = this->h();
  // The cloud was moved with the gripper to the step's end (now + h), and the
  // springs pull the end state (backward Euler), so the pairs are found there
  // too: on the model moved by the same rigid motion, the gripper's over the
  // step, so that cloud and model are compared as seen from the gripper.
  // Pairs found on the start state saw a moving object one step behind its
  // cloud, and their stiffness, which holds each pair's cloud end fixed, then
  // pulled the model back along the surface by the step's motion (measured:
  // 2.7 mm of lag at 10 cm/s, more with stiffer springs). The model carried
  // by its own velocities, x + h v, does as well while moving but overshoots
  // when the gripper stops (4.0-5.2 mm vs 2.8-3.0 mm in FemServerPipeline).
  const Eigen::Isometry3d step = motion.X_WG_next * data_->X_WG.inverse();
  spring_x_.noalias() = step.linear() * data_->x;  // into its buffer: no temporary per step
  spring_x_.colwise() += step.translation();
  // Their damping acts on each node's velocity relative to the cloud, which
  // moves with the gripper (v_G + omega_G x (x_i - x_G) at the node), not on
  // its absolute velocity, which would drag a moving model.
  const Eigen::Vector3d v_G = motion.V_WG.head<3>();
  const Eigen::Vector3d w_G = motion.V_WG.tail<3>();
  const Eigen::Vector3d x_G = data_->X_WG.translation();
  relative_velocity_.resize(3, model_->num_nodes());
  for (int i = 0; i < model_->num_nodes(); ++i) {
    relative_velocity_.col(i) = data_->v.col(i) - (v_G + w_G.cross(data_->x.col(i) - x_G));
  }
  const fem::TrackingOutput& out = tracker_->Step(spring_x_, relative_velocity_, cloud->p_CY);
  if (!out.stats.model_finite) return;
  // The step linearises every force at its start state x: the springs' force
  // there is f(x_p) + K (x_p - x), x_p the moved state. The damping force
  // -c (v - u) in the tracker's forces is made implicit in v: k_ext gets
  // c / h, which puts h c into A_D and -h c v^t into b_D (eq. 17-18), so
  // f_ext gets c v back and keeps c u, u the cloud's velocity.
  for (int i = 0; i < model_->num_nodes(); ++i) {
    const double c = out.damping(i);
    const auto K = out.stiffness_blocks.middleCols<3>(3 * i);
    spring_forces_.col(i) = out.forces.segment<3>(3 * i) + c * relative_velocity_.col(i);
    spring_stiffness_.middleCols<3>(3 * i) = K;
    data_->f_ext.col(i) = out.forces.segment<3>(3 * i) + c * data_->v.col(i) + K * (spring_x_.col(i) - data_->x.col(i));
    data_->k_ext.middleCols<3>(3 * i) = K;
    data_->k_ext.middleCols<3>(3 * i).diagonal().array() += c / h;
  }
  last_cloud_used_ = now;
  report_.used_cloud = true;
  report_.cloud_seq = cloud->seq;
  report_.cloud_utime = cloud->utime;
  report_.residual = out.stats.rms_residual;
}

bool TrackedModel::AdvanceOneStep(const fem::GripperMotion& motion) {
  // The step's model is its start state: J_D, gamma, J_S are linearised
  // there, so x_f and X_CG are read there too.
  for (size_t k = 0; k < object_.feature_nodes.size(); ++k) {
    x_f_.col(static_cast<Eigen::Index>(k)) = data_->x.col(object_.feature_nodes[k]);
  }
  X_CG_step_ = data_->X_WG;
  // With object_jacobians, J_D and J_S come from the object's linearisation
  // after the step: the tracking step needs neither the 7 solves of J_D
  // (unless gamma is the tracking step's) nor a factor of K.
  fem::LinearizeOptions what;
  what.jacobians = !config_.object_jacobians || config_.gamma_from == "tracking";
  what.quasi_static = config_.compute_J_S && !config_.object_jacobians;
  bool ok = fem::Linearize(*model_, data_.get(), what);
  // Advance marks the linearisation as past (the state moved on); J_D, gamma
  // and J_S stay in data as the step's model.
  report_.has_J_S = ok && data_->quasi_static && data_->J_S.allFinite();
  ok = ok && fem::Advance(*model_, motion, data_.get()) && StateIsGood();
  report_.n_inverted = data_->num_inverted;
  if (ok) return true;
  data_->x = good_x_;
  data_->v = good_v_;
  data_->p_GP = good_p_GP_;
  data_->X_WG = good_X_WG_;
  data_->linearized = false;
  return false;
}

bool TrackedModel::LinearizeObject() {
  // The controller's model: the object alone (no tracking springs, which
  // are the observer's) at the state the tracking step just produced, one
  // step ahead of `now`. The next step's ApplyTracking sets f_ext again.
  data_->k_ext.setZero();
  if (config_.gamma_from == "held" && spring_forces_.cols() == data_->f_ext.cols()) {
    // The springs' forces at the tracked state (they were computed at the
    // step's start state): f - k (x - x_start).
    for (int i = 0; i < model_->num_nodes(); ++i) {
      data_->f_ext.col(i) =
          spring_forces_.col(i) - spring_stiffness_.middleCols<3>(3 * i) * (data_->x.col(i) - spring_x_.col(i));
    }
  } else {
    data_->f_ext.setZero();
  }
  for (size_t k = 0; k < object_.feature_nodes.size(); ++k) {
    x_f_.col(static_cast<Eigen::Index>(k)) = data_->x.col(object_.feature_nodes[k]);
  }
  X_CG_step_ = data_->X_WG;
  report_.state_lead = h();
  // gamma stays the tracking step's: the object alone, at a state the cloud
  // holds away from the model's own equilibrium (the model is softer than
  // the object), would predict a phantom free motion that the controller
  // then fights (measured: experiment 2 stuck at 12 mm).
  tracked_gamma_ = data_->gamma;
  // Nothing steps from this linearisation (the next step linearises again
  // with the springs): J_D and gamma need the feature rows of the 7
  // solutions only.
  fem::LinearizeOptions what;
  what.quasi_static = config_.compute_J_S;
  what.feature_rows_only = true;
  bool ok = fem::Linearize(*model_, data_.get(), what);
  if (config_.gamma_from == "tracking") data_->gamma = tracked_gamma_;
  report_.has_J_S = ok && data_->quasi_static && data_->J_S.allFinite();
  return ok && data_->J_D.allFinite() && data_->gamma.allFinite();
}

bool TrackedModel::StateIsGood() const {
  if (!data_->x.allFinite() || !data_->v.allFinite()) return false;
  if (!data_->J_D.allFinite() || !data_->gamma.allFinite()) return false;
  return data_->v.colwise().norm().maxCoeff() <= config_.max_node_speed;
}

}  // namespace femservo

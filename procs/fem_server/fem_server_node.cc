#include "procs/fem_server/fem_server_node.h"

#include <chrono>
#include <cmath>

#include "femservo/heartbeat_t.hpp"
#include "procs/fem_server/cloud_motion.h"
#include "procs/runtime/channels.h"
#include "procs/translators/fem_server_translators.h"

namespace femservo {
namespace {

constexpr double kTetsEvery = 10.0;  // s: FEM_STATE carries the tetrahedra this often

}  // namespace

FemServerNode::FemServerNode(const FemServerConfig& config, ProcessContext& ctx)
    : config_(config), ctx_(ctx), model_(config) {
  spdlog::info("model: {} ({} nodes, {} tets, {} features), E {} Pa, h {:.4f} s, J_S {}", config.object.mesh,
               model_.object().mesh.num_nodes(), model_.object().mesh.num_tets(), model_.object().feature_ids.size(),
               config.object.params.young_modulus, model_.h(), config.compute_J_S ? "on" : "off");
  ctx_.health.state.store(heartbeat_t::STATE_DEGRADED);
  ctx_.health.SetDetail("waiting for ROBOT_STATE");
}

void FemServerNode::Subscribe() {
  ctx_.node.Subscribe<robot_state_t>(
      channels::kRobotState,
      [this](const robot_state_t& m, const RxInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        robot_in_ = RobotSampleFromMessage(m, ctx_.clock.NowSeconds());
        robot_utime_seen_ = std::max(robot_utime_seen_, m.header.utime);
        poses_.Add(m.header.utime, robot_in_.X_CG);
      },
      CheckRobotState);
  ctx_.node.Subscribe<point_cloud_t>(
      channels::kObjectCloud, [this](const point_cloud_t& m, const RxInfo&) { TakeCloud(m, ctx_.clock.NowSeconds()); },
      [this](const point_cloud_t& m) { return CheckPointCloud(m, config_.cloud_max_points); });
}

void FemServerNode::TakeCloud(const point_cloud_t& m, double now) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Age on the senders' stamps (camera exposure vs the robot's newest state),
  // so it holds across hosts and in replay; a cloud is "stale" if the robot
  // has moved on by more than cloud_max_age since it was seen.
  const double age = 1e-6 * static_cast<double>(robot_utime_seen_ - m.header.utime);
  if (robot_utime_seen_ > 0 && age > config_.cloud_max_age) {
    ctx_.health.dropped.fetch_add(1);
    int64_t suppressed = 0;
    if (stale_log_.Allow(&suppressed)) {
      spdlog::warn("OBJECT_CLOUD seq {} dropped: {:.3f} s older than ROBOT_STATE (limit {} s; {} more suppressed)",
                   m.header.seq, age, config_.cloud_max_age, suppressed);
    }
    return;
  }
  CloudSampleFromMessage(m, now, &cloud_in_);
  cloud_new_ = true;
}

void FemServerNode::Tick(int64_t now_utime) {
  const double now = 1e-6 * static_cast<double>(now_utime);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    robot_ = robot_in_;
    if (cloud_new_) {
      cloud_.p_CY.swap(cloud_in_.p_CY);
      cloud_.seq = cloud_in_.seq;
      cloud_.utime = cloud_in_.utime;
      cloud_.received = cloud_in_.received;
      cloud_new_ = false;
      have_cloud_ = true;
    }
    if (have_cloud_) {
      if (config_.compensate_cloud_motion) {
        MoveCloudWithGripper(cloud_, poses_, model_.GripperPoseAfterStep(now, robot_), &cloud_moved_);
      } else {
        cloud_moved_ = cloud_;
      }
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const StepReport& report = model_.Step(now, robot_, have_cloud_ ? &cloud_moved_ : nullptr);
  const double step_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!report.event.empty()) {
    if (report.status == ModelStatus::kRecovered) {
      spdlog::error("{}", report.event);
    } else {
      spdlog::info("{}", report.event);
    }
  }
  ReportHealth(now, report);
  if (model_.phase() == ModelPhase::kWaitingForRobot) return;
  DeformationModelToMessage(model_, report, robot_, step_time, &model_msg_);
  model_msg_.header.utime = now_utime + std::llround(1e6 * report.state_lead);  // the time of the state it describes
  model_msg_.header.seq++;
  ctx_.node.Publish(channels::kDeformationModel, model_msg_);
  if (config_.fem_state_rate > 0 && now >= next_fem_state_) {
    next_fem_state_ = std::max(next_fem_state_ + 1.0 / config_.fem_state_rate, now);
    const bool with_tets = now >= next_tets_;
    if (with_tets) next_tets_ = now + kTetsEvery;
    FemStateToMessage(model_, with_tets, &state_msg_);
    state_msg_.header.utime = model_msg_.header.utime;
    state_msg_.header.seq++;
    ctx_.node.Publish(channels::kFemState, state_msg_);
  }
}

void FemServerNode::ReportHealth(double now, const StepReport& report) {
  (void)now;
  switch (model_.phase()) {
    case ModelPhase::kWaitingForRobot:
      ctx_.health.state.store(heartbeat_t::STATE_DEGRADED);
      ctx_.health.SetDetail("waiting for ROBOT_STATE");
      return;
    case ModelPhase::kAligning:
      ctx_.health.state.store(heartbeat_t::STATE_DEGRADED);
      ctx_.health.SetDetail(have_cloud_ ? "aligning the model to the cloud" : "aligning: waiting for OBJECT_CLOUD");
      return;
    case ModelPhase::kRunning: break;
  }
  const bool good = report.valid && report.status == ModelStatus::kTracked;
  ctx_.health.state.store(good ? heartbeat_t::STATE_RUNNING : heartbeat_t::STATE_DEGRADED);
  char detail[160];
  if (report.status == ModelStatus::kTracked) {
    std::snprintf(detail, sizeof(detail), "tracked, residual %.1f mm, recoveries %lld", 1e3 * report.residual,
                  static_cast<long long>(model_.recoveries()));
  } else if (report.status == ModelStatus::kUntracked) {
    std::snprintf(detail, sizeof(detail), "untracked: no usable OBJECT_CLOUD for %.1f s", config_.untracked_after);
  } else {
    std::snprintf(detail, sizeof(detail), "recovered from a bad step (%lld so far)",
                  static_cast<long long>(model_.recoveries()));
  }
  if (!report.valid && report.status != ModelStatus::kRecovered) {
    std::snprintf(detail, sizeof(detail), "ROBOT_STATE stale: model invalid");
  }
  ctx_.health.SetDetail(detail);
}

}  // namespace femservo

#pragma once
/// @file
/// fem_server's LCM edge: OBJECT_CLOUD and ROBOT_STATE checked into
/// newest-value slots, one TrackedModel step per tick, DEFORMATION_MODEL every
/// step and FEM_STATE at a lower rate.

#include <mutex>

#include "femservo/deformation_model_t.hpp"
#include "femservo/fem_state_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "procs/fem_server/fem_server_config.h"
#include "procs/fem_server/pose_history.h"
#include "procs/fem_server/tracked_model.h"
#include "procs/runtime/logging.h"
#include "procs/runtime/process_main.h"

namespace femservo {

class FemServerNode {
 public:
  FemServerNode(const FemServerConfig& config, ProcessContext& ctx);
  /// Subscribes (before the loop: the first subscribe can block).
  void Subscribe();
  /// One model step at `now_utime` (us, the process clock).
  void Tick(int64_t now_utime);

 private:
  void TakeCloud(const point_cloud_t& m, double now);
  void ReportHealth(double now, const StepReport& report);

  FemServerConfig config_;
  ProcessContext& ctx_;
  TrackedModel model_;

  std::mutex mutex_;  // guards the *_in_ slots, written by the receive thread
  RobotSample robot_in_;
  CloudSample cloud_in_;
  bool cloud_new_ = false;
  int64_t robot_utime_seen_ = 0;  // newest ROBOT_STATE stamp, for the clouds' age

  PoseHistory poses_;  // X_CG by ROBOT_STATE stamp (guarded by mutex_)

  RobotSample robot_;  // the loop's copies
  CloudSample cloud_;         // as received
  CloudSample cloud_moved_;   // moved with the gripper to the step's time
  bool have_cloud_ = false;
  double next_fem_state_ = 0;
  double next_tets_ = 0;
  log::RateLimiter stale_log_{2.0};
  deformation_model_t model_msg_{};
  fem_state_t state_msg_{};
};

}  // namespace femservo

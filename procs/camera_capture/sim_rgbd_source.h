#pragma once
/// @file
/// camera_capture's `sim` backend: renders the newest SIM_OBJECT_TRUTH.

#include <mutex>
#include <optional>

#include "femservo/sim_object_truth_t.hpp"
#include "perception/sim_camera.h"
#include "procs/camera_capture/rgbd_source.h"
#include "procs/runtime/lcm_node.h"

namespace femservo {

class SimRgbdSource final : public RgbdSource {
 public:
  /// Subscribes SIM_OBJECT_TRUTH on `node` (call before node.Start()); a truth
  /// older than `truth_timeout` s (0: never stale) renders no frame.
  SimRgbdSource(LcmNode& node, const perception::SimCameraOptions& options, double truth_timeout);

  std::optional<perception::RgbdImage> Grab(int64_t seq, int64_t exposure_utime) override;

 private:
  perception::SimCamera camera_;
  double truth_timeout_;
  std::mutex mutex_;
  std::optional<perception::SceneTruth> truth_;
  double truth_received_ = 0.0;  // monotonic s
};

}  // namespace femservo

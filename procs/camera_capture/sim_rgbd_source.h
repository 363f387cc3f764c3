#pragma once
/// @file
/// camera_capture's `sim` backend: renders the newest SIM_OBJECT_TRUTH and
/// stamps the frame with that truth's time, the instant the rendered world
/// was in that state (as a device stamps its exposure), not the tick's: the
/// truth comes at its own rate, up to a period before the tick, and a tick
/// stamp put the cloud that much later than the shape it shows (at 10 cm/s
/// and a 30 Hz truth, up to 3 mm). sim_world's truth_rate should be above the
/// camera rate (config/sim_world.yaml: 100 Hz, its physics rate).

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

  /// The frame carries its truth's stamp; exposure_utime (the tick) only
  /// when that truth was shown already.
  std::optional<perception::RgbdImage> Grab(int64_t seq, int64_t exposure_utime) override;

 private:
  perception::SimCamera camera_;
  double truth_timeout_;
  std::mutex mutex_;
  std::optional<perception::SceneTruth> truth_;
  int64_t truth_utime_ = 0;      // its SIM_OBJECT_TRUTH stamp, us
  int64_t last_stamp_ = 0;       // of the last frame, us
  double truth_received_ = 0.0;  // monotonic s
};

}  // namespace femservo

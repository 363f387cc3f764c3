#pragma once
/// @file
/// The newest CAMERA_RGBD frame, for a process that handles frames on its own
/// thread at its own pace (segmenter, marker_tracker).

#include <condition_variable>
#include <mutex>
#include <optional>

#include "femservo/rgbd_frame_t.hpp"
#include "perception/rgbd_image.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/logging.h"
#include "procs/runtime/stop_token.h"

namespace femservo {

/// Subscribes CAMERA_RGBD on `image_node` (checked with CheckRgbdFrame: bad
/// frames are rejected and counted by the node) and keeps the newest frame. A
/// frame replaced before it was taken is counted as dropped; a frame that does
/// not decode (truncated JPEG, ...) is counted as rejected and logged.
class RgbdFrameQueue {
 public:
  /// Subscribes; call before image_node.Start(). `health` gets the counts.
  RgbdFrameQueue(LcmNode& image_node, ProcessHealth& health);

  /// Waits up to `timeout` s for a frame and decodes it; nullopt on timeout,
  /// stop, or a frame that did not decode.
  std::optional<perception::RgbdImage> Next(StopToken& stop, double timeout);

 private:
  ProcessHealth& health_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<rgbd_frame_t> pending_;
  log::RateLimiter limiter_{1.0};
};

}  // namespace femservo

#pragma once
/// @file
/// camera_capture's `realsense` backend: colour and depth aligned to colour
/// (rs2::align) from a D400-series camera through librealsense2's pipeline.
/// Built against the real library when it is found, and always against the
/// stand-in of its API in test/mock_realsense (tested there).

#include <memory>

#include "procs/camera_capture/realsense_options.h"
#include "procs/camera_capture/rgbd_source.h"

namespace femservo {

class RealsenseRgbdSource final : public RgbdSource {
 public:
  /// Asks for colour (RGB8) and depth (Z16) at `width` x `height` px and
  /// `fps` from the device `options.serial` (or the first) and starts it.
  /// A device that cannot be started is not an error here: status() says
  /// why, and Grab() retries every options.reconnect_period.
  RealsenseRgbdSource(const RealsenseOptions& options, int width, int height, int fps);
  ~RealsenseRgbdSource() override;

  /// Waits up to frame_timeout for a frame set, aligns its depth to colour
  /// and returns it with the device's colour intrinsics and the depth
  /// frame's units as depth_scale. Stamped with the device's time when its
  /// domain is the host clock (global or system time), else with
  /// `exposure_utime`. A timeout is a dropped frame; frames missing for
  /// device_timeout, or an rs2::error, make the device lost: status() says
  /// so and the pipeline is restarted every reconnect_period until it runs.
  std::optional<perception::RgbdImage> Grab(int64_t seq, int64_t exposure_utime) override;
  SourceStatus status() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace femservo

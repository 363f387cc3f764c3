#pragma once
/// @file
/// camera_capture's `realsense` backend (built only when librealsense2 is
/// found): colour and depth aligned to colour from a D400-series camera.

#include <memory>

#include "perception/camera_intrinsics.h"
#include "procs/camera_capture/rgbd_source.h"

namespace femservo {

class RealsenseRgbdSource final : public RgbdSource {
 public:
  /// Starts the first device found with colour (RGB8) and depth (Z16) at the
  /// requested size and rate. Throws std::runtime_error when it cannot.
  RealsenseRgbdSource(const perception::CameraIntrinsics& requested, int fps);
  ~RealsenseRgbdSource() override;

  /// Waits up to 1 s for a frame set; the intrinsics and depth scale come from
  /// the device. The stamp is the device's (exposure middle, host clock domain).
  std::optional<perception::RgbdImage> Grab(int64_t seq, int64_t exposure_utime) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace femservo

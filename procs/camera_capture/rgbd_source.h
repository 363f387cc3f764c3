#pragma once
/// @file
/// Where camera_capture's frames come from: the simulated camera or a device.

#include <cstdint>
#include <optional>

#include "perception/rgbd_image.h"

namespace femservo {

/// A source of RGB-D frames, polled once per frame tick.
class RgbdSource {
 public:
  virtual ~RgbdSource() = default;
  /// The frame exposed at `exposure_utime` (us), stamped with `seq`, or
  /// nullopt when none is available (no scene yet, device timeout).
  virtual std::optional<perception::RgbdImage> Grab(int64_t seq, int64_t exposure_utime) = 0;
};

}  // namespace femservo

#pragma once
/// @file
/// Where camera_capture's frames come from: the simulated camera, a device
/// or a recorded sequence.

#include <cstdint>
#include <optional>
#include <string>

#include "perception/rgbd_image.h"

namespace femservo {

/// What a source reports for HEARTBEAT: why it gives no frames now, and its
/// counts since it was made.
struct SourceStatus {
  std::string problem;   ///< "" when frames come as they should
  int64_t dropped = 0;   ///< frames the source lost (device timeouts)
  int64_t rejected = 0;  ///< frames it had but refused (bad files, formats, sizes)
};

/// A source of RGB-D frames, polled once per frame tick.
class RgbdSource {
 public:
  virtual ~RgbdSource() = default;
  /// The frame exposed at `exposure_utime` (us, the tick's time), stamped
  /// with `seq`, or nullopt when none is available (no scene yet, device
  /// timeout). Never throws for bad input: that is counted in status().
  virtual std::optional<perception::RgbdImage> Grab(int64_t seq, int64_t exposure_utime) = 0;
  /// The source's health (default: always fine).
  virtual SourceStatus status() const { return {}; }
};

}  // namespace femservo

// Stand-in of librealsense2 <librealsense2/hpp/rs_processing.hpp>: rs2::align.
#pragma once

#include "librealsense2/hpp/rs_frame.hpp"

namespace rs2 {

/// Aligns depth to another stream (RS2_STREAM_COLOR: depth resampled into
/// the colour camera's pixel grid, with the colour intrinsics).
class align {
 public:
  explicit align(rs2_stream align_to);
  frameset process(frameset frames);

 private:
  rs2_stream align_to_;
};

}  // namespace rs2

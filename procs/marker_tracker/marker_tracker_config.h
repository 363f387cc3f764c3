#pragma once
/// @file
/// Config of femservo_marker_tracker (YAML).
///
///   expected_ids: [0, 1, 2]     # required: reported every frame, invalid when not measured
///   tag_size: 0.03              # m, black border to black border
///   quad_decimate: 1.5          # AprilTag decimation (1.5: 10x faster than 1, as precise)
///   threads: 1
///   depth_region: 0.8           # fraction of the tag side sampled for depth
///   min_valid_depth: 0.3        # least fraction of it with depth, else the tag pose is used
///   border_margin_px: 3
///   min_side_px: 10
///   max_pose_disagreement: 0.02 # m

#include "perception/apriltag_tracker.h"
#include "procs/runtime/config.h"

namespace femservo {

struct MarkerTrackerConfig {
  perception::AprilTagTrackerOptions options;

  void Read(ConfigNode& n);
  void Validate() const;
};

}  // namespace femservo

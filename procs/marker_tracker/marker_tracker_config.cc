#include "procs/marker_tracker/marker_tracker_config.h"

#include <stdexcept>

namespace femservo {

void MarkerTrackerConfig::Read(ConfigNode& n) {
  perception::AprilTagTrackerOptions& o = options;
  n.Require("expected_ids", &o.expected_ids);
  n.Get("tag_size", &o.tag_size);
  n.Get("quad_decimate", &o.quad_decimate);
  n.Get("threads", &o.threads);
  n.Get("depth_region", &o.depth_region);
  n.Get("min_valid_depth", &o.min_valid_depth);
  n.Get("border_margin_px", &o.border_margin_px);
  n.Get("min_side_px", &o.min_side_px);
  n.Get("max_pose_disagreement", &o.max_pose_disagreement);
}

void MarkerTrackerConfig::Validate() const {
  const perception::AprilTagTrackerOptions& o = options;
  CheckConfig(!o.expected_ids.empty(), "expected_ids", "at least one id is needed");
  CheckRange("tag_size", o.tag_size, 0.005, 0.5);
  CheckRange("quad_decimate", o.quad_decimate, 1.0, 8.0);
  CheckRange("threads", o.threads, 1, 16);
  CheckRange("depth_region", o.depth_region, 0.05, 1.0);
  CheckRange("min_valid_depth", o.min_valid_depth, 0.01, 1.0);
  CheckRange("border_margin_px", o.border_margin_px, 0, 100);
  CheckRange("min_side_px", o.min_side_px, 0.0, 1000.0);
  CheckRange("max_pose_disagreement", o.max_pose_disagreement, 0.001, 1.0);
  try {
    o.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError("expected_ids", e.what());
  }
}

}  // namespace femservo

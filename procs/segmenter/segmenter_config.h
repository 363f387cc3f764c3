#pragma once
/// @file
/// Config of femservo_segmenter (YAML; every key optional).
///
///   hsv: {h_min: 5, h_max: 30, s_min: 120, s_max: 255, v_min: 40, v_max: 255}   # OpenCV 8-bit HSV
///   open_px: 3            # morphological opening, px (0: none)
///   close_px: 5           # closing, px (0: none)
///   min_depth: 0.2        # m
///   max_depth: 3.0        # m
///   voxel_leaf: 0.006     # m (0: no voxel grid)
///   outlier_window_px: 2     # outlier neighbours come from the (2 w + 1)^2 pixels around a point
///   outlier_neighbours: 8    # K: mean distance to the K nearest of them, in [0, (2 w + 1)^2 - 1] (0: no outlier removal)
///   outlier_std_ratio: 2.0   # outlier: mean distance > mean + ratio std over the frame's points
///   pcd_dir: ""           # write every pcd_every-th cloud as <pcd_dir>/cloud_<seq>.pcd ("" = never)
///   pcd_every: 1

#include <string>

#include "perception/color_segmenter.h"
#include "procs/runtime/config.h"

namespace femservo {

struct SegmenterConfig {
  perception::SegmenterOptions options;
  std::string pcd_dir;
  int pcd_every = 1;

  void Read(ConfigNode& n);
  void Validate() const;
};

/// Writes `t` under the key `hsv` of the YAML file `path`, keeping its other
/// keys (creates the file when missing). Throws ConfigError naming the path.
void WriteHsvThresholds(const std::string& path, const perception::HsvThresholds& t);

}  // namespace femservo

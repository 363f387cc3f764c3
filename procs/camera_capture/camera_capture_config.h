#pragma once
/// @file
/// Config of femservo_camera_capture (YAML; every key optional).
///
///   backend: sim            # sim (default) | realsense (when built with librealsense2)
///   rate: 30                # Hz, frames per second
///   intrinsics: {width: 640, height: 480, fx: 615, fy: 615, cx: 320, cy: 240}   # px
///   color_encoding: raw     # raw | jpeg
///   depth_encoding: raw     # raw | png
///   jpeg_quality: 90
///   png_compression: 1
///   depth_scale: 0.001      # m per depth unit
///   sim:                    # the simulated camera
///     object_rgb: [255, 150, 30]
///     background_rgb: [40, 60, 90]
///     light_direction_C: [0.3, 0.5, 1.0]
///     ambient: 0.35
///     color_noise_sigma: 2.0          # grey levels
///     exposure_gain_jitter: 0.0       # relative std of brightness
///     exposure_time_jitter: 0.0       # s, std of an error added to each frame's exposure stamp
///     drop_probability: 0.0           # frames lost by the "camera" (seq still advances)
///     background_depth: 0.0           # m; 0 = no wall
///     truth_timeout: 1.0              # s; no frame from a truth older than this (0: never stale)
///     seed: 1
///     depth_noise: {sigma_at_1m: 0.006, max_incidence: 1.30, edge_jump: 0.02, edge_width_px: 1,
///                   dropout_probability: 0.002, min_range: 0.2, max_range: 6.0}
///   X_BC: [16 numbers, row-major]    # camera in base (hand-eye); kept for the robot rendering, unused yet

#include <string>
#include <vector>

#include "perception/sim_camera.h"
#include "procs/perception_lcm/rgbd_frame_translator.h"
#include "procs/runtime/config.h"

namespace femservo {

struct CameraCaptureConfig {
  std::string backend = "sim";
  double rate = 30.0;
  std::string color_encoding = "raw";
  std::string depth_encoding = "raw";
  int jpeg_quality = 90;
  int png_compression = 1;
  double exposure_time_jitter = 0.0;
  double drop_probability = 0.0;
  double truth_timeout = 1.0;
  std::vector<double> X_BC;
  /// The simulated camera (intrinsics, colours, noise, depth scale, seed).
  perception::SimCameraOptions sim;

  void Read(ConfigNode& n);
  void Validate() const;
  RgbdEncoding encoding() const;
};

}  // namespace femservo

#include "procs/camera_capture/camera_capture_config.h"

#include <stdexcept>

#include "procs/runtime/config_eigen.h"

namespace femservo {
void CameraCaptureConfig::Read(ConfigNode& n) {
  n.Get("backend", &backend);
  n.Get("rate", &rate);
  n.Get("color_encoding", &color_encoding);
  n.Get("depth_encoding", &depth_encoding);
  n.Get("jpeg_quality", &jpeg_quality);
  n.Get("png_compression", &png_compression);
  n.Get("depth_scale", &sim.depth_scale);
  n.Get("X_BC", &X_BC);
  ConfigNode k = n.Child("intrinsics");
  k.Get("width", &sim.intrinsics.width_px);
  k.Get("height", &sim.intrinsics.height_px);
  k.Get("fx", &sim.intrinsics.fx_px);
  k.Get("fy", &sim.intrinsics.fy_px);
  k.Get("cx", &sim.intrinsics.cx_px);
  k.Get("cy", &sim.intrinsics.cy_px);
  ConfigNode s = n.Child("sim");
  ReadVector3(s, "object_rgb", &sim.object_rgb);
  ReadVector3(s, "background_rgb", &sim.background_rgb);
  ReadVector3(s, "light_direction_C", &sim.light_direction_C);
  s.Get("ambient", &sim.ambient);
  s.Get("color_noise_sigma", &sim.color_noise_sigma);
  s.Get("exposure_gain_jitter", &sim.exposure_gain_jitter);
  s.Get("exposure_time_jitter", &exposure_time_jitter);
  s.Get("drop_probability", &drop_probability);
  s.Get("background_depth", &sim.background_depth);
  s.Get("marker_offset", &sim.marker_offset);
  s.Get("truth_timeout", &truth_timeout);
  int seed = static_cast<int>(sim.seed);
  s.Get("seed", &seed);
  sim.seed = static_cast<uint32_t>(seed);
  ConfigNode d = s.Child("depth_noise");
  d.Get("sigma_at_1m", &sim.depth_noise.sigma_at_1m);
  d.Get("max_incidence", &sim.depth_noise.max_incidence);
  d.Get("edge_jump", &sim.depth_noise.edge_jump);
  d.Get("edge_width_px", &sim.depth_noise.edge_width_px);
  d.Get("dropout_probability", &sim.depth_noise.dropout_probability);
  d.Get("min_range", &sim.depth_noise.min_range);
  d.Get("max_range", &sim.depth_noise.max_range);
}

void CameraCaptureConfig::Validate() const {
  CheckOneOf("backend", backend, {"sim", "realsense"});
  CheckRange("rate", rate, 1.0, 120.0);
  CheckOneOf("color_encoding", color_encoding, {"raw", "jpeg"});
  CheckOneOf("depth_encoding", depth_encoding, {"raw", "png"});
  CheckRange("jpeg_quality", jpeg_quality, 1, 100);
  CheckRange("png_compression", png_compression, 0, 9);
  CheckRange("sim.exposure_time_jitter", exposure_time_jitter, 0.0, 0.01);
  CheckRange("sim.drop_probability", drop_probability, 0.0, 1.0);
  CheckRange("sim.truth_timeout", truth_timeout, 0.0, 3600.0);
  CheckConfig(X_BC.empty() || X_BC.size() == 16, "X_BC", "needs 16 numbers (4x4 row-major)");
  CheckRange("sim.depth_noise.sigma_at_1m", sim.depth_noise.sigma_at_1m, 0.0, 0.1);
  CheckRange("sim.depth_noise.dropout_probability", sim.depth_noise.dropout_probability, 0.0, 1.0);
  CheckRange("sim.depth_noise.edge_width_px", sim.depth_noise.edge_width_px, 0, 10);
  try {
    sim.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError("sim", e.what());
  }
}

RgbdEncoding CameraCaptureConfig::encoding() const {
  RgbdEncoding e;
  e.color = color_encoding == "jpeg" ? perception::ColorEncoding::kJpeg : perception::ColorEncoding::kRaw;
  e.depth = depth_encoding == "png" ? perception::DepthEncoding::kPng : perception::DepthEncoding::kRaw;
  e.jpeg_quality = jpeg_quality;
  e.png_compression = png_compression;
  return e;
}

}  // namespace femservo

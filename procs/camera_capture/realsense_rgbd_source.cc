// Compiled only when find_package(realsense2) succeeds (not on the dev image:
// this file has not been built there).
#include "procs/camera_capture/realsense_rgbd_source.h"

#include <cstring>
#include <stdexcept>

#include <librealsense2/rs.hpp>

namespace femservo {

struct RealsenseRgbdSource::Impl {
  rs2::pipeline pipeline;
  rs2::align align{RS2_STREAM_COLOR};
  double depth_scale = 0.001;
};

RealsenseRgbdSource::RealsenseRgbdSource(const perception::CameraIntrinsics& requested, int fps)
    : impl_(std::make_unique<Impl>()) {
  rs2::config cfg;
  cfg.enable_stream(RS2_STREAM_COLOR, requested.width_px, requested.height_px, RS2_FORMAT_RGB8, fps);
  cfg.enable_stream(RS2_STREAM_DEPTH, requested.width_px, requested.height_px, RS2_FORMAT_Z16, fps);
  try {
    rs2::pipeline_profile profile = impl_->pipeline.start(cfg);
    impl_->depth_scale = profile.get_device().first<rs2::depth_sensor>().get_depth_scale();
  } catch (const rs2::error& e) {
    throw std::runtime_error(std::string("realsense: cannot start the camera: ") + e.what());
  }
}

RealsenseRgbdSource::~RealsenseRgbdSource() { impl_->pipeline.stop(); }

std::optional<perception::RgbdImage> RealsenseRgbdSource::Grab(int64_t seq, int64_t exposure_utime) {
  rs2::frameset frames;
  if (!impl_->pipeline.try_wait_for_frames(&frames, 1000)) return std::nullopt;
  frames = impl_->align.process(frames);
  const rs2::video_frame color = frames.get_color_frame();
  const rs2::depth_frame depth = frames.get_depth_frame();
  if (!color || !depth) return std::nullopt;
  const rs2_intrinsics k = color.get_profile().as<rs2::video_stream_profile>().get_intrinsics();
  perception::RgbdImage img;
  img.seq = seq;
  // The device stamps the middle of the exposure in ms (global time domain: host clock).
  img.utime = color.get_frame_timestamp_domain() == RS2_TIMESTAMP_DOMAIN_GLOBAL_TIME
                  ? static_cast<int64_t>(color.get_timestamp() * 1e3)
                  : exposure_utime;
  img.intrinsics = {k.width, k.height, k.fx, k.fy, k.ppx, k.ppy};
  img.depth_scale = impl_->depth_scale;
  img.color = cv::Mat(k.height, k.width, CV_8UC3, const_cast<void*>(color.get_data()), color.get_stride_in_bytes()).clone();
  img.depth = cv::Mat(k.height, k.width, CV_16UC1, const_cast<void*>(depth.get_data()), depth.get_stride_in_bytes()).clone();
  return img;
}

}  // namespace femservo

// Compiled against librealsense2 when found, and always against the stand-in
// of its API (test/mock_realsense), so this file is built and tested in CI.
#include "procs/camera_capture/realsense_rgbd_source.h"

#include <cmath>
#include <string>

#include <spdlog/fmt/fmt.h>
#include <librealsense2/rs.hpp>
#include <opencv2/imgproc.hpp>

#include "procs/runtime/logging.h"

namespace femservo {
namespace {

std::string Describe(const rs2::error& e) {
  std::string s = e.what();
  if (!e.get_failed_function().empty()) s += " (in " + e.get_failed_function() + ")";
  return s;
}

/// The colour frame as RGB CV_8UC3; empty for a format it cannot convert.
cv::Mat ToRgb(const rs2::video_frame& f) {
  const int w = f.get_width(), h = f.get_height();
  void* data = const_cast<void*>(f.get_data());
  const size_t stride = static_cast<size_t>(f.get_stride_in_bytes());
  cv::Mat rgb;
  switch (f.get_profile().format()) {
    case RS2_FORMAT_RGB8: return cv::Mat(h, w, CV_8UC3, data, stride).clone();
    case RS2_FORMAT_BGR8: cv::cvtColor(cv::Mat(h, w, CV_8UC3, data, stride), rgb, cv::COLOR_BGR2RGB); return rgb;
    case RS2_FORMAT_RGBA8: cv::cvtColor(cv::Mat(h, w, CV_8UC4, data, stride), rgb, cv::COLOR_RGBA2RGB); return rgb;
    case RS2_FORMAT_BGRA8: cv::cvtColor(cv::Mat(h, w, CV_8UC4, data, stride), rgb, cv::COLOR_BGRA2RGB); return rgb;
    case RS2_FORMAT_Y8: cv::cvtColor(cv::Mat(h, w, CV_8UC1, data, stride), rgb, cv::COLOR_GRAY2RGB); return rgb;
    default: return cv::Mat();
  }
}

}  // namespace

struct RealsenseRgbdSource::Impl {
  RealsenseOptions options;
  rs2::config config;
  rs2::pipeline pipeline;
  rs2::align align{RS2_STREAM_COLOR};
  bool started = false;
  int64_t next_start_utime = 0;  // the next (re)start attempt
  int64_t last_frame_utime = 0;  // the last frame set, or the start
  SourceStatus status;
  log::RateLimiter reject_log{5.0};

  void TryStart(int64_t now_utime);
  void Lose(int64_t now_utime, const std::string& why);
  std::optional<perception::RgbdImage> Convert(rs2::frameset frames, int64_t seq, int64_t now_utime);
  void Reject(const std::string& why) {
    ++status.rejected;
    status.problem = "RealSense frame rejected: " + why;
    int64_t suppressed = 0;
    if (reject_log.Allow(&suppressed)) spdlog::warn("{} ({} more suppressed)", status.problem, suppressed);
  }
};

void RealsenseRgbdSource::Impl::TryStart(int64_t now_utime) {
  if (now_utime < next_start_utime) return;
  next_start_utime = now_utime + static_cast<int64_t>(1e6 * options.reconnect_period);
  try {
    const rs2::pipeline_profile profile = pipeline.start(config);
    started = true;
    last_frame_utime = now_utime;
    const rs2::device device = profile.get_device();
    const float units = device.first<rs2::depth_sensor>().get_depth_scale();
    const rs2_intrinsics k = profile.get_stream(RS2_STREAM_COLOR).as<rs2::video_stream_profile>().get_intrinsics();
    spdlog::info(
        "RealSense {} (serial {}) streaming: colour {}x{} fx {:.2f} fy {:.2f} ppx {:.2f} ppy {:.2f} lens {} "
        "[{:.4f} {:.4f} {:.4f} {:.4f} {:.4f}], depth units {} m",
        device.supports(RS2_CAMERA_INFO_NAME) ? device.get_info(RS2_CAMERA_INFO_NAME) : "?",
        device.supports(RS2_CAMERA_INFO_SERIAL_NUMBER) ? device.get_info(RS2_CAMERA_INFO_SERIAL_NUMBER) : "?", k.width,
        k.height, k.fx, k.fy, k.ppx, k.ppy, rs2_distortion_to_string(k.model), k.coeffs[0], k.coeffs[1], k.coeffs[2],
        k.coeffs[3], k.coeffs[4], units);
    status.problem.clear();
  } catch (const rs2::error& e) {
    status.problem = fmt::format("RealSense not streaming: cannot start it: {}; retrying every {:.1f} s", Describe(e),
                                 options.reconnect_period);
    spdlog::error("{}", status.problem);
  } catch (const std::exception& e) {  // librealsense throws std::runtime_error from some profile queries
    status.problem = std::string("RealSense not streaming: ") + e.what();
    spdlog::error("{}", status.problem);
  }
}

void RealsenseRgbdSource::Impl::Lose(int64_t now_utime, const std::string& why) {
  status.problem = fmt::format("RealSense lost: {}; restarting it every {:.1f} s", why, options.reconnect_period);
  spdlog::error("{}", status.problem);
  try {
    pipeline.stop();
  } catch (const rs2::error& e) {
    spdlog::warn("RealSense: stop: {}", Describe(e));
  }
  started = false;
  next_start_utime = now_utime;
}

std::optional<perception::RgbdImage> RealsenseRgbdSource::Impl::Convert(rs2::frameset frames, int64_t seq,
                                                                        int64_t now_utime) {
  frames = align.process(frames);
  const rs2::video_frame color = frames.get_color_frame();
  const rs2::depth_frame depth = frames.get_depth_frame();
  if (!color || !depth) {
    Reject(std::string("a frame set without ") + (color ? "depth" : "colour"));
    return std::nullopt;
  }
  const rs2_intrinsics k = color.get_profile().as<rs2::video_stream_profile>().get_intrinsics();
  if (depth.get_width() != k.width || depth.get_height() != k.height || color.get_width() != k.width ||
      color.get_height() != k.height) {
    Reject("depth " + std::to_string(depth.get_width()) + "x" + std::to_string(depth.get_height()) +
           " is not aligned to colour " + std::to_string(k.width) + "x" + std::to_string(k.height));
    return std::nullopt;
  }
  perception::RgbdImage img;
  img.color = ToRgb(color);
  if (img.color.empty()) {
    Reject("colour format " + std::to_string(static_cast<int>(color.get_profile().format())) +
           " is not RGB8, BGR8, RGBA8, BGRA8 or Y8");
    return std::nullopt;
  }
  const double units = depth.get_units();
  if (!(std::isfinite(units) && units > 0.0)) {
    Reject("depth units " + std::to_string(units) + " m");
    return std::nullopt;
  }
  img.seq = seq;
  // The device stamps the middle of the exposure in ms; in the global-time
  // and system-time domains that is the host's clock.
  const rs2_timestamp_domain domain = color.get_frame_timestamp_domain();
  img.utime = domain == RS2_TIMESTAMP_DOMAIN_GLOBAL_TIME || domain == RS2_TIMESTAMP_DOMAIN_SYSTEM_TIME
                  ? static_cast<int64_t>(std::llround(color.get_timestamp() * 1e3))
                  : now_utime;
  // librealsense puts pixel (i, j)'s centre at (i, j) (its align maps a
  // pixel's corner at i - 0.5), femservo's convention: ppx, ppy as they are.
  img.intrinsics = {k.width, k.height, k.fx, k.fy, k.ppx, k.ppy};
  // The colour lens as the device reports it: D400 colour sensors report
  // (inverse) Brown-Conrady; the models femservo has no inverse for are refused.
  switch (k.model) {
    case RS2_DISTORTION_NONE: break;
    case RS2_DISTORTION_BROWN_CONRADY: img.intrinsics.distortion_model = "brown_conrady"; break;
    case RS2_DISTORTION_INVERSE_BROWN_CONRADY: img.intrinsics.distortion_model = "inverse_brown_conrady"; break;
    default:
      Reject(std::string("colour distortion model ") + rs2_distortion_to_string(k.model) +
             " (femservo knows none, brown_conrady and inverse_brown_conrady)");
      return std::nullopt;
  }
  for (int i = 0; i < 5; ++i) img.intrinsics.distortion[i] = k.coeffs[i];
  img.depth_scale = units;
  img.depth = cv::Mat(k.height, k.width, CV_16UC1, const_cast<void*>(depth.get_data()),
                      static_cast<size_t>(depth.get_stride_in_bytes()))
                  .clone();
  status.problem.clear();
  return img;
}

RealsenseRgbdSource::RealsenseRgbdSource(const RealsenseOptions& options, int width, int height, int fps)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  if (!options.serial.empty()) impl_->config.enable_device(options.serial);
  impl_->config.enable_stream(RS2_STREAM_COLOR, width, height, RS2_FORMAT_RGB8, fps);
  impl_->config.enable_stream(RS2_STREAM_DEPTH, width, height, RS2_FORMAT_Z16, fps);
}

RealsenseRgbdSource::~RealsenseRgbdSource() {
  if (!impl_->started) return;
  try {
    impl_->pipeline.stop();
  } catch (const rs2::error& e) {
    spdlog::warn("RealSense: stop: {}", Describe(e));
  }
}

SourceStatus RealsenseRgbdSource::status() const { return impl_->status; }

std::optional<perception::RgbdImage> RealsenseRgbdSource::Grab(int64_t seq, int64_t exposure_utime) {
  Impl& s = *impl_;
  if (!s.started) {
    s.TryStart(exposure_utime);
    if (!s.started) return std::nullopt;
  }
  rs2::frameset frames;
  try {
    if (!s.pipeline.try_wait_for_frames(&frames,
                                        static_cast<unsigned int>(std::lround(1e3 * s.options.frame_timeout)))) {
      ++s.status.dropped;
      const double silent = 1e-6 * static_cast<double>(exposure_utime - s.last_frame_utime);
      if (silent > s.options.device_timeout) {
        s.Lose(exposure_utime, fmt::format("no frame set for {:.1f} s (unplugged, or its USB link is down?)", silent));
      }
      return std::nullopt;
    }
    s.last_frame_utime = exposure_utime;
    return s.Convert(frames, seq, exposure_utime);
  } catch (const rs2::error& e) {
    s.Lose(exposure_utime, Describe(e));
    return std::nullopt;
  }
}

}  // namespace femservo

// Stand-in of librealsense2 <librealsense2/hpp/rs_pipeline.hpp> (and
// rs_context.hpp): rs2::context, rs2::config, rs2::pipeline_profile and
// rs2::pipeline with librealsense's signatures.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "librealsense2/hpp/rs_device.hpp"
#include "librealsense2/hpp/rs_frame.hpp"

namespace rs2_mock {

/// One enable_stream request (stand-in for what rs2_config holds).
struct StreamRequest {
  rs2_stream stream = RS2_STREAM_ANY;
  int index = -1;
  int width = 0;
  int height = 0;
  rs2_format format = RS2_FORMAT_ANY;
  int framerate = 0;
};
struct ConfigData {
  std::vector<StreamRequest> streams;
  std::string serial;
};
struct ProfileData {
  std::shared_ptr<const DeviceData> device;
  std::vector<std::shared_ptr<const StreamProfileData>> streams;
};

}  // namespace rs2_mock

namespace rs2 {

class context {
 public:
  context() = default;
};

class config {
 public:
  config() : c_(std::make_shared<rs2_mock::ConfigData>()) {}
  void enable_stream(rs2_stream stream_type, int stream_index, int width, int height,
                     rs2_format format = RS2_FORMAT_ANY, int framerate = 0) {
    c_->streams.push_back({stream_type, stream_index, width, height, format, framerate});
  }
  void enable_stream(rs2_stream stream_type, int stream_index = -1) {
    enable_stream(stream_type, stream_index, 0, 0, RS2_FORMAT_ANY, 0);
  }
  void enable_stream(rs2_stream stream_type, int width, int height, rs2_format format = RS2_FORMAT_ANY,
                     int framerate = 0) {
    enable_stream(stream_type, -1, width, height, format, framerate);
  }
  void enable_stream(rs2_stream stream_type, rs2_format format, int framerate = 0) {
    enable_stream(stream_type, -1, 0, 0, format, framerate);
  }
  void enable_device(const std::string& serial) { c_->serial = serial; }
  void disable_all_streams() { c_->streams.clear(); }

  /// stand-in
  const rs2_mock::ConfigData& data() const { return *c_; }

 private:
  std::shared_ptr<rs2_mock::ConfigData> c_;
};

class pipeline_profile {
 public:
  pipeline_profile() = default;
  std::vector<stream_profile> get_streams() const {
    std::vector<stream_profile> out;
    if (p_) {
      for (const auto& s : p_->streams) out.emplace_back(s);
    }
    return out;
  }
  stream_profile get_stream(rs2_stream stream_type, int stream_index = -1) const {
    for (auto&& s : get_streams()) {
      if (s.stream_type() == stream_type && (stream_index == -1 || s.stream_index() == stream_index)) return s;
    }
    throw std::runtime_error("Profile does not contain the requested stream");
  }
  device get_device() const { return device(p_ ? p_->device : nullptr); }
  operator bool() const { return p_ != nullptr; }

  /// stand-in
  explicit pipeline_profile(std::shared_ptr<const rs2_mock::ProfileData> p) : p_(std::move(p)) {}

 private:
  std::shared_ptr<const rs2_mock::ProfileData> p_;
};

class pipeline {
 public:
  pipeline(context ctx = context());
  pipeline_profile start();
  pipeline_profile start(const config& config);
  void stop();
  frameset wait_for_frames(unsigned int timeout_ms = RS2_DEFAULT_TIMEOUT) const;
  bool poll_for_frames(frameset* f) const;
  bool try_wait_for_frames(frameset* f, unsigned int timeout_ms = RS2_DEFAULT_TIMEOUT) const;
  pipeline_profile get_active_profile() const;

 private:
  std::shared_ptr<rs2_mock::ProfileData> active_;
};

}  // namespace rs2

// Stand-in of librealsense2 <librealsense2/hpp/rs_frame.hpp>: stream
// profiles and frames, with librealsense's signatures. The members marked
// "stand-in" hold the mock's data instead of librealsense's C handles.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "librealsense2/hpp/rs_types.hpp"

namespace rs2_mock {

/// A stream profile of the mock device (stand-in for rs2_stream_profile).
struct StreamProfileData {
  rs2_stream stream = RS2_STREAM_ANY;
  int index = 0;
  rs2_format format = RS2_FORMAT_ANY;
  int fps = 0;
  rs2_intrinsics intrinsics{};
};

/// A frame, or a frame set when `embedded` is not empty (stand-in for rs2_frame).
struct FrameData {
  std::shared_ptr<const StreamProfileData> profile;
  std::vector<uint8_t> data;
  int stride_bytes = 0;
  int bits_per_pixel = 0;
  double timestamp_ms = 0.0;
  rs2_timestamp_domain domain = RS2_TIMESTAMP_DOMAIN_HARDWARE_CLOCK;
  unsigned long long number = 0;
  float depth_units = 0.0f;
  std::vector<std::shared_ptr<const FrameData>> embedded;
};

}  // namespace rs2_mock

namespace rs2 {

class stream_profile {
 public:
  stream_profile() = default;
  int stream_index() const { return p_ ? p_->index : 0; }
  rs2_stream stream_type() const { return p_ ? p_->stream : RS2_STREAM_ANY; }
  rs2_format format() const { return p_ ? p_->format : RS2_FORMAT_ANY; }
  int fps() const { return p_ ? p_->fps : 0; }
  template <class T>
  bool is() const {
    T extension(*this);
    return extension;
  }
  template <class T>
  T as() const {
    T extension(*this);
    return extension;
  }
  operator bool() const { return p_ != nullptr; }

  /// stand-in
  explicit stream_profile(std::shared_ptr<const rs2_mock::StreamProfileData> p) : p_(std::move(p)) {}

 protected:
  std::shared_ptr<const rs2_mock::StreamProfileData> p_;
};

class video_stream_profile : public stream_profile {
 public:
  explicit video_stream_profile(const stream_profile& sp) : stream_profile(sp) {
    if (p_ && (p_->intrinsics.width <= 0 || p_->intrinsics.height <= 0)) p_.reset();
  }
  int width() const { return p_ ? p_->intrinsics.width : 0; }
  int height() const { return p_ ? p_->intrinsics.height : 0; }
  rs2_intrinsics get_intrinsics() const {
    if (!p_) throw error("get_intrinsics: null pointer passed for argument \"profile\"");
    return p_->intrinsics;
  }
};

class frame {
 public:
  frame() = default;
  operator bool() const { return f_ != nullptr; }
  double get_timestamp() const { return Checked().timestamp_ms; }
  rs2_timestamp_domain get_frame_timestamp_domain() const { return Checked().domain; }
  unsigned long long get_frame_number() const { return Checked().number; }
  const void* get_data() const { return Checked().data.data(); }
  int get_data_size() const { return static_cast<int>(Checked().data.size()); }
  stream_profile get_profile() const { return stream_profile(Checked().profile); }
  template <class T>
  bool is() const {
    T extension(*this);
    return extension;
  }
  template <class T>
  T as() const {
    T extension(*this);
    return extension;
  }

  /// stand-in
  explicit frame(std::shared_ptr<const rs2_mock::FrameData> f) : f_(std::move(f)) {}
  /// stand-in
  const std::shared_ptr<const rs2_mock::FrameData>& data() const { return f_; }

 protected:
  const rs2_mock::FrameData& Checked() const {
    if (!f_) throw error("null pointer passed for argument \"frame\"");
    return *f_;
  }
  void reset() { f_.reset(); }
  std::shared_ptr<const rs2_mock::FrameData> f_;
};

class video_frame : public frame {
 public:
  video_frame(const frame& f) : frame(f) {
    if (f_ && (!f_->embedded.empty() || f_->stride_bytes <= 0)) reset();
  }
  int get_width() const { return Checked().profile->intrinsics.width; }
  int get_height() const { return Checked().profile->intrinsics.height; }
  int get_stride_in_bytes() const { return Checked().stride_bytes; }
  int get_bits_per_pixel() const { return Checked().bits_per_pixel; }
  int get_bytes_per_pixel() const { return get_bits_per_pixel() / 8; }
};

class depth_frame : public video_frame {
 public:
  depth_frame(const frame& f) : video_frame(f) {
    if (f_ && f_->profile->stream != RS2_STREAM_DEPTH) reset();
  }
  float get_distance(int x, int y) const {
    const rs2_mock::FrameData& d = Checked();
    const uint8_t* row = d.data.data() + static_cast<size_t>(y) * d.stride_bytes;
    return d.depth_units * reinterpret_cast<const uint16_t*>(row)[x];
  }
  float get_units() const { return Checked().depth_units; }
};

class frameset : public frame {
 public:
  frameset() = default;
  frameset(const frame& f) : frame(f) {
    if (f_ && f_->embedded.empty()) reset();
  }
  size_t size() const { return f_ ? f_->embedded.size() : 0; }
  frame first_or_default(rs2_stream s, rs2_format fmt = RS2_FORMAT_ANY) const {
    if (f_) {
      for (const auto& e : f_->embedded) {
        if (e->profile->stream == s && (fmt == RS2_FORMAT_ANY || e->profile->format == fmt)) return frame(e);
      }
    }
    return frame();
  }
  frame first(rs2_stream s, rs2_format fmt = RS2_FORMAT_ANY) const {
    frame f = first_or_default(s, fmt);
    if (!f) throw error("Frame of requested stream type was not found!");
    return f;
  }
  depth_frame get_depth_frame() const { return first_or_default(RS2_STREAM_DEPTH, RS2_FORMAT_Z16); }
  video_frame get_color_frame() const { return first_or_default(RS2_STREAM_COLOR); }
};

}  // namespace rs2

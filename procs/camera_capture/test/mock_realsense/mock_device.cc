// Implementation of the librealsense2 stand-in (README.md): a pipeline on one
// scripted device, and align to colour.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <thread>

#include "realsense_mock.h"

struct rs2_error {
  std::string message;
  std::string function;
  std::string args;
  rs2_exception_type type;
};

rs2_error* rs2_create_error(const char* what, const char* name, const char* args, rs2_exception_type type) {
  return new rs2_error{what ? what : "", name ? name : "", args ? args : "", type};
}
rs2_exception_type rs2_get_librealsense_exception_type(const rs2_error* e) { return e->type; }
const char* rs2_get_failed_function(const rs2_error* e) { return e->function.c_str(); }
const char* rs2_get_failed_args(const rs2_error* e) { return e->args.c_str(); }
const char* rs2_get_error_message(const rs2_error* e) { return e->message.c_str(); }
void rs2_free_error(rs2_error* e) { delete e; }
const char* rs2_distortion_to_string(rs2_distortion d) {  // librealsense's "less screamy" enum names
  switch (d) {
    case RS2_DISTORTION_NONE: return "None";
    case RS2_DISTORTION_MODIFIED_BROWN_CONRADY: return "Modified Brown Conrady";
    case RS2_DISTORTION_INVERSE_BROWN_CONRADY: return "Inverse Brown Conrady";
    case RS2_DISTORTION_FTHETA: return "Ftheta";
    case RS2_DISTORTION_BROWN_CONRADY: return "Brown Conrady";
    case RS2_DISTORTION_KANNALA_BRANDT4: return "Kannala Brandt4";
    default: return "UNKNOWN";
  }
}

namespace rs2_mock {
namespace {

using Clock = std::chrono::steady_clock;
Clock::time_point g_replug_at;                                  // when an automatic unplug ends
std::map<unsigned long long, std::vector<uint16_t>> g_aligned;  // frame number -> aligned depth

void ApplyEnvironment(Script* s) {
  const char* env = std::getenv("FEMSERVO_RS2_MOCK");
  if (env == nullptr) return;
  std::stringstream in(env);
  for (std::string item; std::getline(in, item, ',');) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = item.substr(0, eq);
    const double v = std::atof(item.c_str() + eq + 1);
    if (key == "unplug_after_frames") s->unplug_after_frames = static_cast<long>(v);
    if (key == "unplug_seconds") s->unplug_seconds = v;
    if (key == "depth_units") s->depth_units = static_cast<float>(v);
    if (key == "disconnect_throws") s->disconnect_throws = v != 0.0;
  }
}

int BitsPerPixel(rs2_format f) {
  switch (f) {
    case RS2_FORMAT_RGB8:
    case RS2_FORMAT_BGR8: return 24;
    case RS2_FORMAT_RGBA8:
    case RS2_FORMAT_BGRA8: return 32;
    case RS2_FORMAT_Y8: return 8;
    case RS2_FORMAT_Z16:
    case RS2_FORMAT_Y16: return 16;
    default: return 0;
  }
}

[[noreturn]] void Throw(const std::string& what, const char* function,
                        rs2_exception_type type = RS2_EXCEPTION_TYPE_UNKNOWN) {
  rs2::error::handle(rs2_create_error(what.c_str(), function, "", type));
  std::abort();  // handle() throws for any error
}

void UpdatePlug(Script& s) {
  if (!s.connected && s.unplug_after_frames == -2 && Clock::now() >= g_replug_at) {
    s.connected = true;
    s.unplug_after_frames = -1;
  }
}

std::vector<uint8_t> Bytes(const std::vector<uint16_t>& v) {
  std::vector<uint8_t> b(2 * v.size());
  std::memcpy(b.data(), v.data(), b.size());
  return b;
}

}  // namespace

Script& script() {
  static Script s = [] {
    Script init;
    ApplyEnvironment(&init);
    return init;
  }();
  return s;
}

void Reset() {
  script() = Script();
  g_aligned.clear();
}

DeviceFrame MakeFrame(const Script& s, unsigned long long number) {
  DeviceFrame f;
  const int w = s.color.width, h = s.color.height;
  f.color.resize(static_cast<size_t>(3 * w * h));
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      uint8_t* p = &f.color[static_cast<size_t>(3 * (v * w + u))];
      p[0] = static_cast<uint8_t>(u + number);
      p[1] = static_cast<uint8_t>(v);
      p[2] = static_cast<uint8_t>(u ^ v);
    }
  }
  const uint16_t z = s.depth_units > 0.0f ? static_cast<uint16_t>(std::lround(0.5 / s.depth_units)) : 0;
  f.depth.assign(static_cast<size_t>(s.depth.width * s.depth.height), z);
  return f;
}

}  // namespace rs2_mock

namespace rs2 {

using rs2_mock::script;

pipeline::pipeline(context) {}

pipeline_profile pipeline::start() { return start(config()); }

pipeline_profile pipeline::start(const config& cfg) {
  rs2_mock::Script& s = script();
  rs2_mock::UpdatePlug(s);
  if (active_) {
    rs2_mock::Throw("start() cannot be called before stop()", "rs2_pipeline_start_with_config",
                    RS2_EXCEPTION_TYPE_WRONG_API_CALL_SEQUENCE);
  }
  if (!s.connected) {
    ++s.failed_starts;
    rs2_mock::Throw("No device connected", "rs2_pipeline_start_with_config");
  }
  if (!cfg.data().serial.empty() && cfg.data().serial != s.serial) {
    ++s.failed_starts;
    rs2_mock::Throw("No device connected", "rs2_pipeline_start_with_config");
  }
  auto color = std::make_shared<rs2_mock::StreamProfileData>();
  *color = {RS2_STREAM_COLOR, 0, RS2_FORMAT_RGB8, 30, s.color};
  auto depth = std::make_shared<rs2_mock::StreamProfileData>();
  *depth = {RS2_STREAM_DEPTH, 0, RS2_FORMAT_Z16, 30, s.depth};
  for (const rs2_mock::StreamRequest& r : cfg.data().streams) {
    rs2_mock::StreamProfileData* p = r.stream == RS2_STREAM_COLOR   ? color.get()
                                     : r.stream == RS2_STREAM_DEPTH ? depth.get()
                                                                    : nullptr;
    const bool size_ok = p != nullptr && (r.width == 0 || r.width == p->intrinsics.width) &&
                         (r.height == 0 || r.height == p->intrinsics.height);
    const bool fps_ok =
        r.framerate == 0 || r.framerate == 6 || r.framerate == 15 || r.framerate == 30 || r.framerate == 60;
    const bool format_ok =
        r.format == RS2_FORMAT_ANY ||
        (r.stream == RS2_STREAM_DEPTH ? r.format == RS2_FORMAT_Z16
                                      : rs2_mock::BitsPerPixel(r.format) >= 8 && r.format != RS2_FORMAT_Z16);
    if (!size_ok || !fps_ok || !format_ok) {
      ++s.failed_starts;
      rs2_mock::Throw("Couldn't resolve requests", "rs2_pipeline_start_with_config");
    }
    if (r.format != RS2_FORMAT_ANY) p->format = r.format;
    if (r.framerate != 0) p->fps = r.framerate;
  }
  auto device = std::make_shared<rs2_mock::DeviceData>();
  device->info = {{RS2_CAMERA_INFO_NAME, s.name}, {RS2_CAMERA_INFO_SERIAL_NUMBER, s.serial}};
  auto depth_sensor = std::make_shared<rs2_mock::SensorData>();
  depth_sensor->depth = true;
  depth_sensor->options[RS2_OPTION_DEPTH_UNITS] = s.depth_units;
  device->sensors = {depth_sensor, std::make_shared<rs2_mock::SensorData>()};
  active_ = std::make_shared<rs2_mock::ProfileData>();
  active_->device = device;
  active_->streams = {color, depth};
  s.requests = cfg.data().streams;
  s.requested_serial = cfg.data().serial;
  ++s.starts;
  s.streaming = true;
  return pipeline_profile(active_);
}

void pipeline::stop() {
  if (!active_) {
    rs2_mock::Throw("stop() cannot be called before start()", "rs2_pipeline_stop",
                    RS2_EXCEPTION_TYPE_WRONG_API_CALL_SEQUENCE);
  }
  active_.reset();
  ++script().stops;
  script().streaming = false;
}

pipeline_profile pipeline::get_active_profile() const {
  if (!active_) {
    rs2_mock::Throw("get_active_profile() can only be called between a start() and a following stop()",
                    "rs2_pipeline_get_active_profile", RS2_EXCEPTION_TYPE_WRONG_API_CALL_SEQUENCE);
  }
  return pipeline_profile(active_);
}

bool pipeline::try_wait_for_frames(frameset* f, unsigned int timeout_ms) const {
  if (f == nullptr) throw std::invalid_argument("null frameset");
  if (!active_) {
    rs2_mock::Throw("try_wait_for_frames cannot be called before start()", "rs2_pipeline_try_wait_for_frames",
                    RS2_EXCEPTION_TYPE_WRONG_API_CALL_SEQUENCE);
  }
  rs2_mock::Script& s = script();
  rs2_mock::UpdatePlug(s);
  ++s.waits;
  s.last_timeout_ms = timeout_ms;
  if (!s.connected || s.drop_next > 0) {
    if (s.connected) --s.drop_next;
    ++s.timeouts;
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
    if (!s.connected && s.disconnect_throws) {
      rs2_mock::Throw("Camera disconnected (stand-in)", "rs2_pipeline_try_wait_for_frames",
                      RS2_EXCEPTION_TYPE_CAMERA_DISCONNECTED);
    }
    return false;
  }
  rs2_mock::DeviceFrame next;
  if (s.frames.empty()) {
    next = rs2_mock::MakeFrame(s, s.delivered);
  } else {
    next = std::move(s.frames.front());
    s.frames.pop_front();
  }
  const unsigned long long number = s.delivered++;
  const double stamp =
      next.timestamp_ms >= 0.0
          ? next.timestamp_ms
          : std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
  auto set = std::make_shared<rs2_mock::FrameData>();
  auto color = std::make_shared<rs2_mock::FrameData>();
  color->profile = active_->streams[0];
  color->bits_per_pixel = rs2_mock::BitsPerPixel(color->profile->format);
  color->stride_bytes = color->profile->intrinsics.width * color->bits_per_pixel / 8;
  color->data = std::move(next.color);
  auto depth = std::make_shared<rs2_mock::FrameData>();
  depth->profile = active_->streams[1];
  depth->bits_per_pixel = 16;
  depth->stride_bytes = 2 * depth->profile->intrinsics.width;
  depth->data = rs2_mock::Bytes(next.depth);
  depth->depth_units = s.depth_units;
  for (rs2_mock::FrameData* d : {color.get(), depth.get(), set.get()}) {
    d->timestamp_ms = stamp;
    d->domain = next.domain;
    d->number = number;
  }
  if (!next.depth_aligned.empty()) rs2_mock::g_aligned[number] = std::move(next.depth_aligned);
  set->embedded = {color, depth};
  *f = frameset(frame(set));
  if (s.unplug_after_frames >= 0 && static_cast<long>(s.delivered) >= s.unplug_after_frames) {
    s.connected = false;
    s.unplug_after_frames = -2;  // replugs by itself (UpdatePlug)
    rs2_mock::g_replug_at = rs2_mock::Clock::now() + std::chrono::duration_cast<rs2_mock::Clock::duration>(
                                                         std::chrono::duration<double>(s.unplug_seconds));
  }
  return true;
}

bool pipeline::poll_for_frames(frameset* f) const { return try_wait_for_frames(f, 0); }

frameset pipeline::wait_for_frames(unsigned int timeout_ms) const {
  frameset f;
  if (try_wait_for_frames(&f, timeout_ms)) return f;
  if (!script().connected) {
    throw error("Device disconnected. Failed to recconect: No device connected" + std::to_string(timeout_ms));
  }
  throw error("Frame didn't arrive within " + std::to_string(timeout_ms));
}

align::align(rs2_stream align_to) : align_to_(align_to) {}

frameset align::process(frameset frames) {
  rs2_mock::Script& s = script();
  s.align_to = align_to_;
  if (align_to_ != RS2_STREAM_COLOR) {
    rs2_mock::Throw("the stand-in aligns depth to colour only", "rs2_create_align", RS2_EXCEPTION_TYPE_NOT_IMPLEMENTED);
  }
  const video_frame color = frames.get_color_frame();
  const depth_frame depth = frames.get_depth_frame();
  if (!color || !depth) return frames;
  ++s.aligned;
  const rs2_intrinsics& kc = color.get_profile().as<video_stream_profile>().get_intrinsics();
  const rs2_intrinsics& kd = depth.get_profile().as<video_stream_profile>().get_intrinsics();
  auto profile = std::make_shared<rs2_mock::StreamProfileData>(*depth.data()->profile);
  profile->intrinsics = kc;  // the aligned depth has the colour camera's geometry
  auto out = std::make_shared<rs2_mock::FrameData>(*depth.data());
  out->profile = profile;
  out->stride_bytes = 2 * kc.width;
  auto it = rs2_mock::g_aligned.find(depth.get_frame_number());
  std::vector<uint16_t> z;
  if (it != rs2_mock::g_aligned.end()) {
    z = std::move(it->second);
    rs2_mock::g_aligned.erase(it);
  } else {
    z.resize(static_cast<size_t>(kc.width * kc.height));
    const uint16_t* src = static_cast<const uint16_t*>(depth.get_data());
    for (int v = 0; v < kc.height; ++v) {
      for (int u = 0; u < kc.width; ++u) {
        z[static_cast<size_t>(v * kc.width + u)] =
            src[(v * kd.height / kc.height) * kd.width + u * kd.width / kc.width];
      }
    }
  }
  out->data = rs2_mock::Bytes(z);
  auto set = std::make_shared<rs2_mock::FrameData>(*frames.data());
  set->embedded = {color.data(), out};
  return frameset(frame(set));
}

}  // namespace rs2

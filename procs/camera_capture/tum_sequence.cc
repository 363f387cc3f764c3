#include "procs/camera_capture/tum_sequence.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "procs/runtime/config_archive.h"

namespace femservo {
namespace {

bool Exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

struct Entry {
  int64_t utime;
  std::string path;
};

/// "stamp path" lines of an index file; '#' lines and blank lines skipped.
std::vector<Entry> ReadIndex(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw SequenceError(file + ": cannot be read");
  std::vector<Entry> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    std::string stamp, path;
    fields >> stamp >> path;
    const std::string where = file + ":" + std::to_string(n);
    if (path.empty()) throw SequenceError(where + ": expected 'timestamp path', got '" + line.substr(0, 200) + "'");
    out.push_back({ParseStamp(stamp, where), path});
  }
  return out;
}

std::vector<SequenceFrame> ReadAssociations(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw SequenceError(file + ": cannot be read");
  std::vector<SequenceFrame> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    std::string t_rgb, rgb, t_depth, depth;
    fields >> t_rgb >> rgb >> t_depth >> depth;
    const std::string where = file + ":" + std::to_string(n);
    if (depth.empty()) {
      throw SequenceError(where + ": expected 'stamp rgb/x.png stamp depth/y.png', got '" + line.substr(0, 200) + "'");
    }
    ParseStamp(t_depth, where);
    out.push_back({ParseStamp(t_rgb, where), rgb, depth});
  }
  return out;
}

std::vector<SequenceFrame> Associate(const std::vector<Entry>& rgb, std::vector<Entry> depth, double max_difference) {
  std::sort(depth.begin(), depth.end(), [](const Entry& a, const Entry& b) { return a.utime < b.utime; });
  const int64_t max_us = static_cast<int64_t>(std::llround(1e6 * max_difference));
  std::vector<SequenceFrame> out;
  for (const Entry& c : rgb) {
    auto it =
        std::lower_bound(depth.begin(), depth.end(), c.utime, [](const Entry& e, int64_t t) { return e.utime < t; });
    const Entry* best = nullptr;
    for (auto cand : {it, it == depth.begin() ? depth.end() : it - 1}) {
      if (cand == depth.end()) continue;
      if (best == nullptr || std::llabs(cand->utime - c.utime) < std::llabs(best->utime - c.utime)) best = &*cand;
    }
    if (best != nullptr && std::llabs(best->utime - c.utime) <= max_us) out.push_back({c.utime, c.path, best->path});
  }
  return out;
}

cv::Mat ColorToRgb(const cv::Mat& m, const std::string& file) {
  cv::Mat rgb;
  if (m.depth() != CV_8U) throw SequenceError(file + ": colour must be 8-bit per channel, this one is not");
  switch (m.channels()) {
    case 1: cv::cvtColor(m, rgb, cv::COLOR_GRAY2RGB); break;
    case 3: cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(m, rgb, cv::COLOR_BGRA2RGB); break;
    default: throw SequenceError(file + ": colour with " + std::to_string(m.channels()) + " channels");
  }
  return rgb;
}

cv::Mat DepthToUnits(const cv::Mat& m, double depth_scale, const std::string& file) {
  if (m.channels() != 1) {
    throw SequenceError(file + ": depth with " + std::to_string(m.channels()) +
                        " channels; a depth image has one (16-bit units, or float m)");
  }
  if (m.depth() == CV_16U) return m;
  if (m.depth() != CV_32F && m.depth() != CV_64F) {
    throw SequenceError(file + ": " + (m.depth() == CV_8U ? std::string("8-bit") : std::string("this")) +
                        " depth cannot hold depths: a depth image is 16-bit (units of depth_scale) or float (m)");
  }
  cv::Mat m64;
  m.convertTo(m64, CV_64F);
  cv::Mat units(m.rows, m.cols, CV_16UC1);
  for (int v = 0; v < m.rows; ++v) {
    for (int u = 0; u < m.cols; ++u) {
      const double z = m64.at<double>(v, u) / depth_scale;
      units.at<uint16_t>(v, u) =
          std::isfinite(z) && z > 0.0 && z <= 65535.0 ? static_cast<uint16_t>(std::lround(z)) : 0;
    }
  }
  return units;
}

}  // namespace

std::string FormatStamp(int64_t utime) {
  char buf[40];
  const int64_t s = utime / 1000000, us = utime % 1000000;
  std::snprintf(buf, sizeof buf, "%lld.%06lld", static_cast<long long>(s), static_cast<long long>(us < 0 ? -us : us));
  return buf;
}

int64_t ParseStamp(const std::string& text, const std::string& where) {
  const size_t dot = text.find('.');
  const std::string whole = text.substr(0, dot);
  std::string frac = dot == std::string::npos ? "" : text.substr(dot + 1);
  const auto digits = [](const std::string& s) { return s.find_first_not_of("0123456789") == std::string::npos; };
  if (whole.empty() || whole.size() > 12 || !digits(whole) || frac.size() > 9 || !digits(frac)) {
    throw SequenceError(where + ": '" + text.substr(0, 40) + "' is not a timestamp in s (e.g. 1305031102.175304)");
  }
  frac = (frac + "000000").substr(0, 6);  // finer than 1 us is cut
  return std::stoll(whole) * 1000000 + std::stoll(frac);
}

TumSequence ReadTumSequence(const std::string& dir, double max_difference) {
  TumSequence seq;
  seq.dir = dir;
  const std::string camera = dir + "/camera.yaml";
  if (!Exists(dir)) throw SequenceError(dir + ": no such folder");
  if (!Exists(camera)) {
    throw SequenceError(camera + ": missing; it gives the colour camera's intrinsics and the depth_scale, e.g.\n" +
                        PrintConfig(SequenceCamera{}));
  }
  seq.camera = LoadConfig<SequenceCamera>(camera);
  seq.camera.intrinsics.Validate();
  if (seq.camera.pixel_centre == "half") {  // to femservo's convention: centre of pixel i at i
    for (perception::CameraIntrinsics* k : {&seq.camera.intrinsics, &seq.camera.depth_intrinsics}) {
      k->cx_px -= 0.5;
      k->cy_px -= 0.5;
    }
    seq.camera.pixel_centre = "integer";
  }
  if (!seq.camera.depth_registered) {
    try {
      seq.registration = std::make_shared<const perception::DepthRegistration>(seq.camera.depth_intrinsics,
                                                                               seq.camera.X_CD, seq.camera.intrinsics);
    } catch (const std::invalid_argument& e) {
      throw SequenceError(camera + ": depth_intrinsics / X_CD: " + e.what());
    }
  }
  if (Exists(dir + "/associations.txt")) {
    seq.frames = ReadAssociations(dir + "/associations.txt");
  } else {
    const std::vector<Entry> rgb = ReadIndex(dir + "/rgb.txt");  // first: its errors first
    seq.frames = Associate(rgb, ReadIndex(dir + "/depth.txt"), max_difference);
  }
  std::stable_sort(seq.frames.begin(), seq.frames.end(),
                   [](const SequenceFrame& a, const SequenceFrame& b) { return a.utime < b.utime; });
  if (seq.frames.empty()) throw SequenceError(dir + ": no colour image has a depth image (associations) to play");
  return seq;
}

perception::RgbdImage LoadTumFrame(const TumSequence& seq, size_t i) {
  const SequenceFrame& f = seq.frames.at(i);
  const perception::CameraIntrinsics& k = seq.camera.intrinsics;
  perception::RgbdImage img;
  img.utime = f.utime;
  img.intrinsics = k;
  img.depth_scale = seq.camera.depth_scale;
  const std::string color_file = seq.dir + "/" + f.color_path;
  const std::string depth_file = seq.dir + "/" + f.depth_path;
  for (const std::string* file : {&color_file, &depth_file}) {
    if (!Exists(*file)) throw SequenceError(*file + ": missing");
  }
  const cv::Mat color = cv::imread(color_file, cv::IMREAD_UNCHANGED);
  if (color.empty()) throw SequenceError(color_file + ": not a readable image (broken or truncated?)");
  const cv::Mat depth = cv::imread(depth_file, cv::IMREAD_UNCHANGED);
  if (depth.empty()) throw SequenceError(depth_file + ": not a readable image (broken or truncated?)");
  const perception::CameraIntrinsics& kd = seq.registration ? seq.registration->depth() : k;
  for (const auto& [file, m, cam] :
       {std::tuple<const std::string&, const cv::Mat&, const perception::CameraIntrinsics&>{color_file, color, k},
        {depth_file, depth, kd}}) {
    if (m.cols != cam.width_px || m.rows != cam.height_px) {
      throw SequenceError(file + ": " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                          ", but camera.yaml says " + std::to_string(cam.width_px) + "x" +
                          std::to_string(cam.height_px));
    }
  }
  img.color = ColorToRgb(color, color_file);
  img.depth = DepthToUnits(depth, img.depth_scale, depth_file);
  if (seq.registration) {
    cv::Mat registered;
    seq.registration->Register(img.depth, img.depth_scale, &registered);
    img.depth = registered;
  }
  return img;
}

}  // namespace femservo

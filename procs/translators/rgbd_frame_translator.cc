#include "procs/translators/rgbd_frame_translator.h"

#include <cmath>
#include <stdexcept>

namespace femservo {
namespace {

using perception::ColorEncoding;
using perception::DepthEncoding;

std::optional<std::string> CheckRaw(const char* what, int32_t size, int32_t stride, int32_t bytes_per_px, int32_t w,
                                    int32_t h) {
  if (stride < bytes_per_px * w) {
    return std::string(what) + " stride " + std::to_string(stride) + " < " + std::to_string(bytes_per_px * w);
  }
  const int64_t need = static_cast<int64_t>(stride) * (h - 1) + static_cast<int64_t>(bytes_per_px) * w;
  if (size < need || size > static_cast<int64_t>(stride) * h) {
    return std::string(what) + " size " + std::to_string(size) + " does not match " + std::to_string(w) + "x" +
           std::to_string(h) + " with stride " + std::to_string(stride);
  }
  return std::nullopt;
}

}  // namespace

const char* LensModelName(int8_t code) {
  switch (code) {
    case rgbd_frame_t::DISTORTION_BROWN_CONRADY: return "brown_conrady";
    case rgbd_frame_t::DISTORTION_INVERSE_BROWN_CONRADY: return "inverse_brown_conrady";
    default: return "none";
  }
}

int8_t LensModelCode(const std::string& name) {
  if (name == "brown_conrady") return rgbd_frame_t::DISTORTION_BROWN_CONRADY;
  if (name == "inverse_brown_conrady") return rgbd_frame_t::DISTORTION_INVERSE_BROWN_CONRADY;
  if (name == "none") return rgbd_frame_t::DISTORTION_NONE;
  throw std::invalid_argument("unknown lens model '" + name + "'");
}

std::optional<std::string> CheckRgbdFrame(const rgbd_frame_t& m) {
  if (m.width < 1 || m.width > 8192 || m.height < 1 || m.height > 8192) {
    return "image size " + std::to_string(m.width) + "x" + std::to_string(m.height) + " outside [1, 8192]";
  }
  if (!(std::isfinite(m.fx) && m.fx > 0.0 && std::isfinite(m.fy) && m.fy > 0.0 && std::isfinite(m.cx) &&
        std::isfinite(m.cy))) {
    return "bad intrinsics fx " + std::to_string(m.fx) + " fy " + std::to_string(m.fy);
  }
  if (m.distortion_model < rgbd_frame_t::DISTORTION_NONE ||
      m.distortion_model > rgbd_frame_t::DISTORTION_INVERSE_BROWN_CONRADY) {
    return "unknown distortion model " + std::to_string(m.distortion_model);
  }
  for (double c : m.distortion) {
    if (!(std::isfinite(c) && std::abs(c) <= 100.0))
      return "distortion coefficient " + std::to_string(c) + " not in [-100, 100]";
  }
  if (!(std::isfinite(m.depth_scale) && m.depth_scale > 0.0)) return "depth_scale must be > 0";
  if (m.color_size != static_cast<int32_t>(m.color_data.size()) ||
      m.depth_size != static_cast<int32_t>(m.depth_data.size())) {
    return "data sizes do not match their length fields";
  }
  if (m.color_encoding == rgbd_frame_t::ENCODING_RAW) {
    if (auto e = CheckRaw("raw colour", m.color_size, m.color_stride, 3, m.width, m.height)) return e;
  } else if (m.color_encoding != rgbd_frame_t::ENCODING_JPEG) {
    return "unknown colour encoding " + std::to_string(m.color_encoding);
  }
  if (m.depth_encoding == rgbd_frame_t::ENCODING_RAW) {
    if (auto e = CheckRaw("raw depth", m.depth_size, m.depth_stride, 2, m.width, m.height)) return e;
  } else if (m.depth_encoding != rgbd_frame_t::ENCODING_PNG) {
    return "unknown depth encoding " + std::to_string(m.depth_encoding);
  }
  return std::nullopt;
}

perception::RgbdImage RgbdImageFromMessage(const rgbd_frame_t& m) {
  if (std::optional<std::string> err = CheckRgbdFrame(m)) throw perception::ImageDecodeError(*err);
  perception::RgbdImage img;
  img.seq = m.header.seq;
  img.utime = m.header.utime;
  img.intrinsics = {m.width, m.height, m.fx, m.fy, m.cx, m.cy};
  img.intrinsics.distortion_model = LensModelName(m.distortion_model);
  for (int i = 0; i < 5; ++i) img.intrinsics.distortion[i] = m.distortion[i];
  img.depth_scale = m.depth_scale;
  img.color = perception::DecodeColor(
      m.color_data.data(), m.color_data.size(),
      m.color_encoding == rgbd_frame_t::ENCODING_JPEG ? ColorEncoding::kJpeg : ColorEncoding::kRaw, m.width, m.height,
      m.color_stride);
  img.depth = perception::DecodeDepth(
      m.depth_data.data(), m.depth_data.size(),
      m.depth_encoding == rgbd_frame_t::ENCODING_PNG ? DepthEncoding::kPng : DepthEncoding::kRaw, m.width, m.height,
      m.depth_stride);
  return img;
}

rgbd_frame_t RgbdImageToMessage(const perception::RgbdImage& image, const RgbdEncoding& e) {
  rgbd_frame_t m;
  m.header.utime = image.utime;
  m.header.seq = image.seq;
  m.header.frame = "C";
  const perception::CameraIntrinsics& k = image.intrinsics;
  m.width = k.width_px;
  m.height = k.height_px;
  m.fx = k.fx_px;
  m.fy = k.fy_px;
  m.cx = k.cx_px;
  m.cy = k.cy_px;
  m.distortion_model = LensModelCode(k.distortion_model);
  for (int i = 0; i < 5; ++i) m.distortion[i] = k.distortion_model == "none" ? 0.0 : k.distortion[i];
  const bool jpeg = e.color == ColorEncoding::kJpeg;
  m.color_encoding = jpeg ? rgbd_frame_t::ENCODING_JPEG : rgbd_frame_t::ENCODING_RAW;
  m.color_data = perception::EncodeColor(image.color, e.color, e.jpeg_quality);
  m.color_stride = jpeg ? 0 : 3 * k.width_px;
  m.color_size = static_cast<int32_t>(m.color_data.size());
  const bool png = e.depth == DepthEncoding::kPng;
  m.depth_encoding = png ? rgbd_frame_t::ENCODING_PNG : rgbd_frame_t::ENCODING_RAW;
  m.depth_data = perception::EncodeDepth(image.depth, e.depth, e.png_compression);
  m.depth_stride = png ? 0 : 2 * k.width_px;
  m.depth_scale = image.depth_scale;
  m.depth_size = static_cast<int32_t>(m.depth_data.size());
  return m;
}

}  // namespace femservo

#pragma once
/// @file
/// CAMERA_RGBD (rgbd_frame_t) <-> perception::RgbdImage.

#include <optional>
#include <string>

#include "femservo/rgbd_frame_t.hpp"
#include "perception/image_codec.h"
#include "perception/rgbd_image.h"

namespace femservo {

/// Cheap checks of a frame before any decoding (for LcmNode::Subscribe):
/// size in [1, 8192] px, intrinsics finite with fx, fy > 0, a known lens
/// model with coefficients in [-100, 100], known encodings, depth_scale > 0, raw sizes and strides consistent. The
/// error, or nullopt.
std::optional<std::string> CheckRgbdFrame(const rgbd_frame_t& msg);

/// Decodes a frame. Throws perception::ImageDecodeError naming the problem
/// (everything CheckRgbdFrame finds, plus truncated or corrupt JPEG/PNG and
/// images whose decoded size differs from width x height).
perception::RgbdImage RgbdImageFromMessage(const rgbd_frame_t& msg);

/// CameraIntrinsics::distortion_model of a DISTORTION_* code ("none" for an
/// unknown one, which CheckRgbdFrame refuses first), and back (throws
/// std::invalid_argument for a name CameraIntrinsics does not know).
const char* LensModelName(int8_t code);
int8_t LensModelCode(const std::string& name);

struct RgbdEncoding {
  perception::ColorEncoding color = perception::ColorEncoding::kRaw;
  perception::DepthEncoding depth = perception::DepthEncoding::kRaw;
  int jpeg_quality = 90;
  int png_compression = 1;
};

/// Encodes an image (header.utime = image.utime, header.seq = image.seq, frame "C").
/// Precondition: colour RGB CV_8UC3 and depth CV_16UC1 of the intrinsics' size.
rgbd_frame_t RgbdImageToMessage(const perception::RgbdImage& image, const RgbdEncoding& encoding);

}  // namespace femservo

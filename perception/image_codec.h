#pragma once
/// @file
/// Wire encodings of the colour and depth images (raw, JPEG colour, PNG
/// depth) and their checked decoding.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace femservo::perception {

enum class ColorEncoding { kRaw, kJpeg };
enum class DepthEncoding { kRaw, kPng };

/// A frame that cannot be decoded: size mismatch, truncated or corrupt data.
class ImageDecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Encodes an RGB CV_8UC3 image: raw = packed rows (stride 3 width), or JPEG
/// with `jpeg_quality` in [1, 100].
std::vector<uint8_t> EncodeColor(const cv::Mat& rgb, ColorEncoding encoding, int jpeg_quality = 90);
/// Encodes a CV_16UC1 depth image: raw = little-endian rows (stride 2 width),
/// or 16-bit greyscale PNG (lossless) with `png_compression` in [0, 9].
std::vector<uint8_t> EncodeDepth(const cv::Mat& depth, DepthEncoding encoding, int png_compression = 1);

/// Decodes colour to RGB CV_8UC3 of width x height. Raw: `stride` >= 3 width
/// and size >= stride (height - 1) + 3 width. JPEG: complete (SOI ... EOI) and
/// of the announced size. Throws ImageDecodeError saying what is wrong.
cv::Mat DecodeColor(const uint8_t* data, size_t size, ColorEncoding encoding, int width, int height, int stride);
/// Decodes depth to CV_16UC1 of width x height; same checks (PNG: ends with IEND).
cv::Mat DecodeDepth(const uint8_t* data, size_t size, DepthEncoding encoding, int width, int height, int stride);

}  // namespace femservo::perception

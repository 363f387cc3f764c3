#include "perception/image_codec.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace femservo::perception {
namespace {

cv::Mat SomeColor() {
  cv::Mat rgb(48, 64, CV_8UC3);
  cv::randu(rgb, 0, 255);
  cv::GaussianBlur(rgb, rgb, {5, 5}, 2.0);
  return rgb;
}

TEST(ImageCodec, RawAndPngAreLossless) {
  const cv::Mat rgb = SomeColor();
  const std::vector<uint8_t> raw = EncodeColor(rgb, ColorEncoding::kRaw);
  EXPECT_EQ(raw.size(), 64u * 48 * 3);
  EXPECT_EQ(cv::norm(DecodeColor(raw.data(), raw.size(), ColorEncoding::kRaw, 64, 48, 192), rgb, cv::NORM_INF), 0.0);
  cv::Mat depth(48, 64, CV_16UC1);
  cv::randu(depth, 0, 65535);
  for (DepthEncoding e : {DepthEncoding::kRaw, DepthEncoding::kPng}) {
    const std::vector<uint8_t> d = EncodeDepth(depth, e);
    EXPECT_EQ(cv::norm(DecodeDepth(d.data(), d.size(), e, 64, 48, e == DepthEncoding::kRaw ? 128 : 0), depth,
                       cv::NORM_INF), 0.0);
  }
}

TEST(ImageCodec, JpegKeepsChannelOrder) {
  cv::Mat rgb(48, 64, CV_8UC3, cv::Scalar(250, 120, 20));
  const std::vector<uint8_t> jpg = EncodeColor(rgb, ColorEncoding::kJpeg, 95);
  const cv::Mat back = DecodeColor(jpg.data(), jpg.size(), ColorEncoding::kJpeg, 64, 48, 0);
  EXPECT_LT(cv::norm(back, rgb, cv::NORM_INF), 6.0);
}

TEST(ImageCodec, RejectsTruncatedAndMismatchedImages) {
  const cv::Mat rgb = SomeColor();
  std::vector<uint8_t> jpg = EncodeColor(rgb, ColorEncoding::kJpeg);
  std::vector<uint8_t> cut(jpg.begin(), jpg.begin() + static_cast<long>(jpg.size() / 2));
  EXPECT_THROW(DecodeColor(cut.data(), cut.size(), ColorEncoding::kJpeg, 64, 48, 0), ImageDecodeError);
  EXPECT_THROW(DecodeColor(jpg.data(), jpg.size(), ColorEncoding::kJpeg, 640, 480, 0), ImageDecodeError);
  const std::vector<uint8_t> raw = EncodeColor(rgb, ColorEncoding::kRaw);
  EXPECT_THROW(DecodeColor(raw.data(), raw.size() - 1, ColorEncoding::kRaw, 64, 48, 192), ImageDecodeError);
  EXPECT_THROW(DecodeColor(raw.data(), raw.size(), ColorEncoding::kRaw, 64, 48, 100), ImageDecodeError);
  cv::Mat depth(48, 64, CV_16UC1, cv::Scalar(500));
  std::vector<uint8_t> png = EncodeDepth(depth, DepthEncoding::kPng);
  png.resize(png.size() - 10);
  EXPECT_THROW(DecodeDepth(png.data(), png.size(), DepthEncoding::kPng, 64, 48, 0), ImageDecodeError);
  std::vector<uint8_t> garbage(1000, 0xAB);
  EXPECT_THROW(DecodeDepth(garbage.data(), garbage.size(), DepthEncoding::kPng, 64, 48, 0), ImageDecodeError);
}

}  // namespace
}  // namespace femservo::perception

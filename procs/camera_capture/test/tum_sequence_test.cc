// The TUM RGB-D layout: stamps, the writer and the reader, and bad input.
#include "procs/camera_capture/tum_sequence.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "procs/camera_capture/test/test_sequences.h"
#include "procs/camera_capture/tum_sequence_writer.h"
#include "procs/runtime/config.h"
#include "procs/translators/rgbd_frame_translator.h"

namespace femservo {
namespace {

using testing::RenderedFrames;
using testing::ScratchDir;

bool SameMat(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() && std::equal(a.datastart, a.dataend, b.datastart, b.dataend);
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(TumSequence, StampsReadBackExactly) {
  for (int64_t t : {int64_t{0}, int64_t{1}, int64_t{1305031102175304}, int64_t{1'700'000'000'999'999}}) {
    EXPECT_EQ(ParseStamp(FormatStamp(t), "x"), t) << FormatStamp(t);
  }
  EXPECT_EQ(FormatStamp(1305031102175304), "1305031102.175304");
  EXPECT_EQ(ParseStamp("1305031102.1753", "x"), 1305031102175300);
  EXPECT_EQ(ParseStamp("12", "x"), 12000000);
  EXPECT_NE(ErrorOf([] { ParseStamp("1.2e9", "rgb.txt:4"); }).find("rgb.txt:4: '1.2e9' is not a timestamp"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseStamp("-3.0", "f"); }), "");
}

TEST(TumSequence, SimFramesRoundTripBitForBit) {
  ScratchDir dir;
  const std::vector<perception::RgbdImage> frames = RenderedFrames(4);
  {
    TumSequenceWriter writer(dir.File("seq"));
    for (const perception::RgbdImage& f : frames) writer.Write(f);
    writer.Finish();
    EXPECT_EQ(writer.frames(), 4);
  }
  const TumSequence seq = ReadTumSequence(dir.File("seq"));
  ASSERT_EQ(seq.frames.size(), frames.size());
  for (size_t i = 0; i < frames.size(); ++i) {
    perception::RgbdImage back = LoadTumFrame(seq, i);
    back.seq = frames[i].seq;
    EXPECT_EQ(back.utime, frames[i].utime);
    EXPECT_TRUE(SameMat(back.color, frames[i].color)) << i;
    EXPECT_TRUE(SameMat(back.depth, frames[i].depth)) << i;
    // The whole CAMERA_RGBD message, intrinsics and depth_scale included.
    const rgbd_frame_t a = RgbdImageToMessage(frames[i], RgbdEncoding{});
    const rgbd_frame_t b = RgbdImageToMessage(back, RgbdEncoding{});
    std::vector<uint8_t> ea(a.getEncodedSize()), eb(b.getEncodedSize());
    a.encode(ea.data(), 0, static_cast<int>(ea.size()));
    b.encode(eb.data(), 0, static_cast<int>(eb.size()));
    EXPECT_EQ(ea, eb) << "frame " << i;
  }
  // Without associations.txt the reader pairs rgb.txt and depth.txt itself.
  ASSERT_EQ(std::remove(dir.File("seq/associations.txt").c_str()), 0);
  EXPECT_EQ(ReadTumSequence(dir.File("seq")).frames.size(), frames.size());
}

TEST(TumSequence, IntrinsicsInTheHalfPixelConventionAreConvertedWhenSaidSo) {
  ScratchDir dir;
  const std::vector<perception::RgbdImage> frames = RenderedFrames(1);
  {
    TumSequenceWriter writer(dir.path());
    writer.Write(frames[0]);
  }
  const perception::CameraIntrinsics& k = frames[0].intrinsics;
  // The same camera as an AprilTag or OpenGL user writes it: centres at i + 0.5.
  const auto camera = [&](const std::string& convention) {
    Write(dir.File("camera.yaml"),
          "intrinsics: {width_px: " + std::to_string(k.width_px) + ", height_px: " + std::to_string(k.height_px) +
              ", fx_px: " + std::to_string(k.fx_px) + ", fy_px: " + std::to_string(k.fy_px) +
              ", cx_px: " + std::to_string(k.cx_px + 0.5) + ", cy_px: " + std::to_string(k.cy_px + 0.5) +
              "}\ndepth_scale: 0.0002\n" + convention);
    return ReadTumSequence(dir.path()).camera;
  };
  const SequenceCamera half = camera("pixel_centre: half\n");
  EXPECT_EQ(half.intrinsics.cx_px, k.cx_px);
  EXPECT_EQ(half.intrinsics.cy_px, k.cy_px);
  EXPECT_EQ(half.pixel_centre, "integer");
  EXPECT_EQ(camera("").intrinsics.cx_px, k.cx_px + 0.5);  // not said: taken as written
  EXPECT_NE(ErrorOf([&] { camera("pixel_centre: corner\n"); }).find("pixel_centre"), std::string::npos);
}

TEST(TumSequence, DepthFromASeparateDepthCameraIsRegisteredToColourWhenSaidSo) {
  // A colour camera and a depth camera 15 mm to its left with its own
  // intrinsics, as an unaligned recording of a D435 holds them.
  perception::SimCameraOptions co, dopt;
  co.depth_scale = dopt.depth_scale = 0.0002;
  for (perception::SimCameraOptions* o : {&co, &dopt}) {
    o->depth_noise.sigma_at_1m = 0.0;
    o->depth_noise.dropout_probability = 0.0;
  }
  dopt.intrinsics.fx_px = dopt.intrinsics.fy_px = 385.0;
  dopt.intrinsics.cx_px = 318.5;
  Eigen::Isometry3d X_CD = Eigen::Isometry3d::Identity();
  X_CD.translation().x() = -0.015;
  const perception::SceneTruth scene =
      perception::MakeSphereScene({0.01, 0.02, 0.5}, 0.1, {{0, 0, -1}}, {0}, 0.03, 24, 48);
  perception::SceneTruth in_depth = scene;
  for (Eigen::Vector3f& v : in_depth.mesh.vertices_C) v = (X_CD.inverse() * v.cast<double>()).cast<float>();
  for (perception::MarkerTruth& m : in_depth.markers) m.p_CM = X_CD.inverse() * m.p_CM;
  const perception::RgbdImage color = perception::SimCamera(co).Render(scene, 0, 0);
  const perception::RgbdImage depth = perception::SimCamera(dopt).Render(in_depth, 0, 0);
  ScratchDir dir;
  ASSERT_EQ(::mkdir(dir.File("rgb").c_str(), 0755), 0);
  ASSERT_EQ(::mkdir(dir.File("depth").c_str(), 0755), 0);
  cv::Mat bgr;
  cv::cvtColor(color.color, bgr, cv::COLOR_RGB2BGR);
  ASSERT_TRUE(cv::imwrite(dir.File("rgb/1.000000.png"), bgr));
  ASSERT_TRUE(cv::imwrite(dir.File("depth/1.000000.png"), depth.depth));
  Write(dir.File("rgb.txt"), "1.000000 rgb/1.000000.png\n");
  Write(dir.File("depth.txt"), "1.000000 depth/1.000000.png\n");
  const std::string camera =
      "intrinsics: {width_px: 640, height_px: 480, fx_px: 615, fy_px: 615, cx_px: 320, cy_px: 240}\n"
      "depth_scale: 0.0002\n";
  const std::string unregistered =
      "depth_registered: false\n"
      "depth_intrinsics: {width_px: 640, height_px: 480, fx_px: 385, fy_px: 385, cx_px: 318.5, cy_px: 240}\n"
      "X_CD: {translation: [-0.015, 0, 0], rpy: [0, 0, 0]}\n";

  const auto agreement = [&](const perception::RgbdImage& img) {
    int both = 0, close = 0;
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        const int t = color.depth.at<uint16_t>(v, u), r = img.depth.at<uint16_t>(v, u);
        if (t == 0) continue;
        ++both;
        close += r != 0 && std::abs(r - t) * 0.0002 < 0.002;
      }
    }
    return static_cast<double>(close) / both;
  };
  Write(dir.File("camera.yaml"), camera + unregistered);
  const TumSequence seq = ReadTumSequence(dir.path());
  ASSERT_TRUE(seq.registration);
  const double registered = agreement(LoadTumFrame(seq, 0));
  Write(dir.File("camera.yaml"), camera);  // the same files taken as registered
  const double as_is = agreement(LoadTumFrame(ReadTumSequence(dir.path()), 0));
  std::printf("colour pixels with the colour camera's depth within 2 mm: %.1f %% registered, %.1f %% as recorded\n",
              100 * registered, 100 * as_is);
  EXPECT_GT(registered, 0.95);
  EXPECT_LT(as_is, 0.6);
  // A depth image of another size than depth_intrinsics is named.
  Write(dir.File("camera.yaml"), camera +
                                     "depth_registered: false\n"
                                     "depth_intrinsics: {width_px: 320, height_px: 240, fx_px: 192, fy_px: 192, "
                                     "cx_px: 160, cy_px: 120}\n");
  EXPECT_NE(ErrorOf([&] { LoadTumFrame(ReadTumSequence(dir.path()), 0); }).find("320x240"), std::string::npos);
}

TEST(TumSequence, WriterRefusesAnotherCameraAndStampsOutOfOrder) {
  ScratchDir dir;
  std::vector<perception::RgbdImage> frames = RenderedFrames(2);
  TumSequenceWriter writer(dir.File("seq"));
  writer.Write(frames[0]);
  perception::RgbdImage other = frames[1];
  other.depth_scale = 0.001;
  EXPECT_NE(ErrorOf([&] { writer.Write(other); }).find("another camera"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { writer.Write(frames[0]); }).find("not after the last"), std::string::npos);
  writer.Write(frames[1]);
  EXPECT_EQ(writer.frames(), 2);
  EXPECT_NE(ErrorOf([&] { TumSequenceWriter again(dir.File("seq")); }).find("holds a sequence already"),
            std::string::npos);
}

TEST(TumSequence, AssociatesEachColourImageWithTheNearestDepthWithinTheLimit) {
  ScratchDir dir;
  Write(dir.File("camera.yaml"),
        "intrinsics: {width_px: 4, height_px: 2, fx_px: 5, fy_px: 5, cx_px: 2, cy_px: 1}\n"
        "depth_scale: 0.0002\n");
  Write(dir.File("rgb.txt"), "# colour\n10.000000 rgb/a.png\n10.100000 rgb/b.png\n10.200000 rgb/c.png\n");
  Write(dir.File("depth.txt"), "# depth\n10.010000 depth/a.png\n10.095000 depth/b.png\n10.300000 depth/c.png\n");
  const TumSequence seq = ReadTumSequence(dir.path(), 0.02);
  ASSERT_EQ(seq.frames.size(), 2u);  // c has no depth within 20 ms
  EXPECT_EQ(seq.frames[0].depth_path, "depth/a.png");
  EXPECT_EQ(seq.frames[1].utime, 10'100'000);
  EXPECT_EQ(seq.frames[1].depth_path, "depth/b.png");
  EXPECT_EQ(ReadTumSequence(dir.path(), 0.2).frames.size(), 3u);
}

TEST(TumSequence, ABadFolderOrIndexIsAnErrorNamingTheFile) {
  ScratchDir dir;
  EXPECT_NE(ErrorOf([&] { ReadTumSequence(dir.File("none")); }).find("none: no such folder"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadTumSequence(dir.path()); }).find("camera.yaml: missing; it gives"), std::string::npos);
  Write(dir.File("camera.yaml"), "intrinsics: {width_px: 4, height_px: 2, fx_px: 5, fy_px: 5, cx_px: 2, cy_px: 1}\n");
  EXPECT_NE(ErrorOf([&] { ReadTumSequence(dir.path()); }).find("depth_scale"), std::string::npos);
  Write(dir.File("camera.yaml"),
        "intrinsics: {width_px: 4, height_px: 2, fx_px: 5, fy_px: 5, cx_px: 2, cy_px: 1}\n"
        "depth_scale: 0.0002\n");
  EXPECT_NE(ErrorOf([&] { ReadTumSequence(dir.path()); }).find("rgb.txt: cannot be read"), std::string::npos)
      << ErrorOf([&] { ReadTumSequence(dir.path()); });
  Write(dir.File("rgb.txt"), "# colour\n10.0 rgb/a.png\nrgb/b.png\n");
  Write(dir.File("depth.txt"), "");
  EXPECT_NE(ErrorOf([&] { ReadTumSequence(dir.path()); }).find("rgb.txt:3: expected 'timestamp path'"),
            std::string::npos);
  Write(dir.File("rgb.txt"), "10.0 rgb/a.png\n");
  EXPECT_NE(ErrorOf([&] { ReadTumSequence(dir.path()); }).find("no colour image has a depth image"), std::string::npos);
}

TEST(TumSequence, ABadFrameIsAnErrorNamingItsFile) {
  ScratchDir dir;
  {
    TumSequenceWriter writer(dir.path());
    for (const perception::RgbdImage& f : RenderedFrames(1)) writer.Write(f);
  }
  const TumSequence seq = ReadTumSequence(dir.path());
  const std::string rgb = dir.File(seq.frames[0].color_path), depth = dir.File(seq.frames[0].depth_path);
  const cv::Mat color = cv::imread(rgb, cv::IMREAD_UNCHANGED), z = cv::imread(depth, cv::IMREAD_UNCHANGED);
  const auto error = [&] { return ErrorOf([&] { LoadTumFrame(seq, 0); }); };

  std::string png;
  {
    std::ifstream in(depth, std::ios::binary);
    png.assign(std::istreambuf_iterator<char>(in), {});
  }
  Write(depth, png.substr(0, png.size() / 2));  // truncated
  EXPECT_NE(error().find(depth + ": not a readable image"), std::string::npos) << error();
  ASSERT_TRUE(cv::imwrite(depth, cv::Mat(z.rows / 2, z.cols, CV_16UC1, cv::Scalar(100))));
  EXPECT_NE(error().find("640x240, but camera.yaml says 640x480"), std::string::npos) << error();
  cv::Mat z8;
  z.convertTo(z8, CV_8U, 1.0 / 256);
  ASSERT_TRUE(cv::imwrite(depth, z8));
  EXPECT_NE(error().find("8-bit depth cannot hold depths"), std::string::npos) << error();
  std::remove(depth.c_str());
  EXPECT_NE(error().find(depth + ": missing"), std::string::npos) << error();

  // Float depth in m with NaN holes (TIFF), and a grey colour image: handled.
  cv::Mat metres(z.rows, z.cols, CV_32FC1);
  for (int v = 0; v < z.rows; ++v) {
    for (int u = 0; u < z.cols; ++u) metres.at<float>(v, u) = u % 7 == 0 ? NAN : 0.5f + 0.0001f * u;
  }
  ASSERT_TRUE(cv::imwrite(dir.File("depth/m.tiff"), metres));
  Write(dir.File("associations.txt"), FormatStamp(seq.frames[0].utime) + " " + seq.frames[0].color_path + " " +
                                          FormatStamp(seq.frames[0].utime) + " depth/m.tiff\n");
  cv::Mat grey;
  cv::cvtColor(color, grey, cv::COLOR_BGR2GRAY);
  ASSERT_TRUE(cv::imwrite(rgb, grey));
  const perception::RgbdImage img = LoadTumFrame(ReadTumSequence(dir.path()), 0);
  EXPECT_EQ(img.color.type(), CV_8UC3);
  EXPECT_EQ(img.color.at<cv::Vec3b>(10, 10)[0], grey.at<uint8_t>(10, 10));
  EXPECT_EQ(img.depth.at<uint16_t>(5, 0), 0);  // NaN: no measurement
  EXPECT_NEAR(img.DepthAt(100, 5), 0.5 + 0.0001 * 100, 0.0002);
}

}  // namespace
}  // namespace femservo

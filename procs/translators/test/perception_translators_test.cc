#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "perception/sample_scenes.h"
#include "perception/sim_camera.h"
#include "procs/translators/cloud_translator.h"
#include "procs/translators/feature_translator.h"
#include "procs/translators/rgbd_frame_translator.h"
#include "procs/translators/truth_translator.h"

namespace femservo {
namespace {

using perception::ColorEncoding;
using perception::DepthEncoding;

perception::RgbdImage SomeImage() {
  perception::SimCamera cam(perception::SimCameraOptions{});
  return cam.Render(perception::MakeSphereScene({0, 0, 0.6}, 0.1, {{0, 0, -1}}, {4}, 0.03), 17, 1234567);
}

TEST(RgbdFrameTranslator, RoundTripsEveryEncoding) {
  const perception::RgbdImage img = SomeImage();
  for (ColorEncoding c : {ColorEncoding::kRaw, ColorEncoding::kJpeg}) {
    for (DepthEncoding d : {DepthEncoding::kRaw, DepthEncoding::kPng}) {
      const rgbd_frame_t m = RgbdImageToMessage(img, {c, d, 90, 1});
      EXPECT_FALSE(CheckRgbdFrame(m));
      EXPECT_EQ(m.header.seq, 17);
      EXPECT_EQ(m.header.utime, 1234567);
      const perception::RgbdImage back = RgbdImageFromMessage(m);
      EXPECT_EQ(back.seq, 17);
      EXPECT_EQ(back.intrinsics.fx_px, img.intrinsics.fx_px);
      EXPECT_EQ(cv::norm(back.depth, img.depth, cv::NORM_INF), 0.0);  // depth is always lossless
      EXPECT_LT(cv::norm(back.color, img.color, cv::NORM_L1) / img.color.total(),
                c == ColorEncoding::kRaw ? 1e-9 : 8.0);
    }
  }
}

TEST(RgbdFrameTranslator, CarriesTheLens) {
  perception::RgbdImage img = SomeImage();
  for (const char* model : {"brown_conrady", "inverse_brown_conrady"}) {
    img.intrinsics.distortion_model = model;
    img.intrinsics.distortion << -0.1, 0.02, 0.001, -0.002, 0.003;
    const rgbd_frame_t m = RgbdImageToMessage(img, {});
    EXPECT_EQ(m.distortion_model, LensModelCode(model));
    const perception::RgbdImage back = RgbdImageFromMessage(m);
    EXPECT_EQ(back.intrinsics, img.intrinsics) << model;
  }
  img.intrinsics = img.intrinsics.Pinhole();
  const rgbd_frame_t pinhole = RgbdImageToMessage(img, {});
  EXPECT_EQ(pinhole.distortion_model, rgbd_frame_t::DISTORTION_NONE);
  EXPECT_FALSE(RgbdImageFromMessage(pinhole).intrinsics.HasDistortion());
}

TEST(RgbdFrameTranslator, RejectsMalformedFrames) {
  const perception::RgbdImage img = SomeImage();
  const rgbd_frame_t good = RgbdImageToMessage(img, {ColorEncoding::kJpeg, DepthEncoding::kRaw, 90, 1});
  std::vector<rgbd_frame_t> bad(8, good);
  bad[0].width = 700;                                    // size mismatch (raw depth stride < 2 width)
  bad[1].color_encoding = 7;                             // unknown encoding
  bad[2].fx = 0.0;                                       // zero intrinsics
  bad[3].fy = std::numeric_limits<double>::quiet_NaN();  // NaN intrinsics
  bad[4].depth_data.resize(1000);                        // raw depth too short
  bad[4].depth_size = 1000;
  bad[5].depth_scale = 0.0;
  bad[6].distortion_model = 5;  // a lens model nobody knows
  bad[7].distortion[2] = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < bad.size(); ++i) {
    EXPECT_TRUE(CheckRgbdFrame(bad[i])) << i;
    EXPECT_THROW(RgbdImageFromMessage(bad[i]), perception::ImageDecodeError) << i;
  }
  rgbd_frame_t smaller = good;  // JPEG of another size than the frame says
  smaller.width = 320;
  EXPECT_THROW(RgbdImageFromMessage(smaller), perception::ImageDecodeError);
  rgbd_frame_t truncated = good;  // truncated JPEG: passes the cheap check
  truncated.color_data.resize(truncated.color_data.size() / 2);
  truncated.color_size = static_cast<int32_t>(truncated.color_data.size());
  EXPECT_FALSE(CheckRgbdFrame(truncated));
  EXPECT_THROW(RgbdImageFromMessage(truncated), perception::ImageDecodeError);
}

TEST(TruthTranslator, RoundTripsAndRejectsBadIndices) {
  const perception::SceneTruth s =
      perception::MakeSphereScene({0, 0, 0.6}, 0.1, {{0, 0, -1}, {1, 0, -1}}, {4, 9}, 0.03);
  sim_object_truth_t m = SceneTruthToMessage(s, 3, 99);
  EXPECT_FALSE(CheckSimObjectTruth(m));
  const perception::SceneTruth back = SceneTruthFromMessage(m);
  EXPECT_EQ(back.mesh.vertices_C.size(), s.mesh.vertices_C.size());
  EXPECT_EQ(back.mesh.triangles, s.mesh.triangles);
  ASSERT_EQ(back.markers.size(), 2u);
  EXPECT_EQ(back.markers[1].id, 9);
  EXPECT_LT((back.markers[1].p_CM - s.markers[1].p_CM).norm(), 1e-12);
  m.triangles[5] = m.n_vertices;
  EXPECT_TRUE(CheckSimObjectTruth(m));
  EXPECT_THROW(SceneTruthFromMessage(m), std::invalid_argument);
}

TEST(OutputTranslators, CarryTheSourceFrameStamps) {
  const perception::RgbdImage img = SomeImage();
  const point_cloud_t c = CloudToMessage({{1, 2, 3}, {4, 5, 6}}, img, 5);
  EXPECT_EQ(c.source_seq, 17);
  EXPECT_EQ(c.source_utime, 1234567);
  EXPECT_EQ(c.header.seq, 5);
  EXPECT_EQ(c.n, 2);
  EXPECT_EQ(CloudFromMessage(c)[1], Eigen::Vector3f(4, 5, 6));
  perception::MarkerMeasurement ok, lost;
  ok.id = 3;
  ok.valid = true;
  ok.p_C = {0.1, 0.2, 0.5};
  ok.quality = 0.8f;
  lost.id = 4;
  const feature_points_t f = FeaturesToMessage({ok, lost}, img, 6);
  EXPECT_EQ(f.source_seq, 17);
  EXPECT_EQ(f.n, 2);
  EXPECT_EQ(f.ids, (std::vector<int32_t>{3, 4}));
  EXPECT_TRUE(f.valid[0]);
  EXPECT_FALSE(f.valid[1]);
  EXPECT_DOUBLE_EQ(f.p_C[2], 0.5);
  EXPECT_EQ(f.quality[1], 0.0f);
}

}  // namespace
}  // namespace femservo

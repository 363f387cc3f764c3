#include "perception/sim_camera.h"

#include <cmath>

#include <gtest/gtest.h>

#include "perception/sample_scenes.h"

namespace femservo::perception {
namespace {

SceneTruth Wall(double z) {
  SceneTruth s;
  s.mesh = MakeBox({0, 0, z + 0.05}, {1.0, 1.0, 0.05}, 2);
  return s;
}

/// Std (m) of sensor minus true depth over the valid pixels of a centred window.
double DepthErrorStd(double z, int* valid_out) {
  SimCameraOptions o;
  o.depth_noise.dropout_probability = 0.0;
  o.depth_scale = 0.0001;  // fine quantisation: measure the noise, not the steps
  SimCamera cam(o);
  const RgbdImage img = cam.Render(Wall(z), 0, 0);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = 140; v < 340; ++v) {
    for (int u = 220; u < 420; ++u) {
      if (img.depth.at<uint16_t>(v, u) == 0) continue;
      const double e = img.DepthAt(u, v) - cam.true_depth().at<float>(v, u);
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  *valid_out = n;
  return std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

TEST(SimCamera, DepthNoiseGrowsLikeZSquared) {
  int n = 0;
  const double s05 = DepthErrorStd(0.5, &n);
  EXPECT_EQ(n, 200 * 200);
  const double s10 = DepthErrorStd(1.0, &n);
  // Default: 6 mm at 1 m, so 1.5 mm at 0.5 m (the D435 figure of the issue).
  EXPECT_NEAR(s05, 0.0015, 0.0002);
  EXPECT_NEAR(s10, 0.006, 0.0006);
}

TEST(SimCamera, NoDepthAtGrazingAnglesAndSilhouettes) {
  SimCameraOptions o;
  o.depth_noise.dropout_probability = 0.0;
  SimCamera cam(o);
  SceneTruth s;
  s.mesh = MakeUvSphere({0, 0, 0.6}, 0.1, 48, 96);
  const RgbdImage img = cam.Render(s, 3, 123);
  EXPECT_EQ(img.seq, 3);
  EXPECT_EQ(img.utime, 123);
  EXPECT_NEAR(img.DepthAt(320, 240), 0.5, 0.01);
  // Along the row through the centre, the last object pixels (grazing, edge) have no depth.
  int last_object = 0;
  for (int u = 320; u < 640; ++u) {
    if (cam.true_depth().at<float>(240, u) < 10.f) last_object = u;
  }
  ASSERT_GT(last_object, 400);
  EXPECT_EQ(img.depth.at<uint16_t>(240, last_object), 0);
  EXPECT_EQ(img.depth.at<uint16_t>(240, last_object - 1), 0);
  EXPECT_GT(img.depth.at<uint16_t>(240, last_object - 15), 0);
  EXPECT_EQ(img.depth.at<uint16_t>(10, 10), 0);  // background: nothing measured
}

TEST(SimCamera, ObjectBackgroundAndTagColours) {
  SimCameraOptions o;
  SimCamera cam(o);
  SceneTruth s = MakeSphereScene({0, 0, 0.6}, 0.1, {{0, 0, -1}}, {7}, 0.04);
  const RgbdImage img = cam.Render(s, 0, 0);
  const cv::Vec3b bg = img.color.at<cv::Vec3b>(10, 10);
  EXPECT_NEAR(bg[2], 90, 8);
  const cv::Vec3b obj = img.color.at<cv::Vec3b>(240, 320 + 60);  // on the sphere, off the tag
  EXPECT_GT(obj[0], obj[2] + 60);                                // orange: red >> blue
  // The tag (4 cm at 0.5 m: 49 px black border) has black and white pixels.
  int dark = 0, white = 0;
  for (int v = 220; v < 260; ++v) {
    for (int u = 300; u < 340; ++u) {
      const cv::Vec3b p = img.color.at<cv::Vec3b>(v, u);
      if (p[0] < 40 && p[2] < 40) ++dark;
      if (p[0] > 150 && p[2] > 150) ++white;
    }
  }
  EXPECT_GT(dark, 100);
  EXPECT_GT(white, 100);
}

TEST(SimCamera, RejectsBadOptions) {
  SimCameraOptions o;
  o.intrinsics.fx_px = 0.0;
  EXPECT_THROW(SimCamera{o}, std::invalid_argument);
  o = SimCameraOptions{};
  o.ambient = 2.0;
  EXPECT_THROW(SimCamera{o}, std::invalid_argument);
}

}  // namespace
}  // namespace femservo::perception

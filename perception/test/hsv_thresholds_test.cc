#include "perception/hsv_thresholds.h"

#include <gtest/gtest.h>

#include "perception/sample_scenes.h"
#include "perception/sim_camera.h"

namespace femservo::perception {
namespace {

/// Fraction of object pixels (true depth, not a tag) in `mask`, and of the others.
std::pair<double, double> Rates(const SimCamera& cam, const cv::Mat& mask) {
  int obj = 0, obj_hit = 0, bg = 0, bg_hit = 0;
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      const bool is_obj = cam.true_depth().at<float>(v, u) < 10.f;
      (is_obj ? obj : bg)++;
      if (mask.at<uint8_t>(v, u)) (is_obj ? obj_hit : bg_hit)++;
    }
  }
  return {static_cast<double>(obj_hit) / obj, static_cast<double>(bg_hit) / bg};
}

TEST(HsvThresholds, ProposedFromARegionSegmentTheObject) {
  SimCameraOptions o;
  o.exposure_gain_jitter = 0.0;
  SimCamera cam(o);
  SceneTruth scene;
  scene.mesh = MakeUvSphere({0, 0, 0.6}, 0.1, 32, 64);
  const RgbdImage img = cam.Render(scene, 0, 0);
  const HsvThresholds t = ProposeHsvThresholds(img.color, cv::Rect(290, 210, 60, 60));
  cv::Mat hsv, mask;
  ThresholdHsv(img.color, t, &hsv, &mask);
  const auto [hit, false_alarm] = Rates(cam, mask);
  EXPECT_GT(hit, 0.97) << "h " << t.h_min << ".." << t.h_max << " s " << t.s_min << " v " << t.v_min;
  EXPECT_LT(false_alarm, 0.001);
}

TEST(HsvThresholds, HueRangeWrapsForRed) {
  SimCameraOptions o;
  o.object_rgb = {230, 20, 40};  // a crimson: hue just below 180
  SimCamera cam(o);
  SceneTruth scene;
  scene.mesh = MakeUvSphere({0, 0, 0.6}, 0.1, 32, 64);
  const RgbdImage img = cam.Render(scene, 0, 0);
  const HsvThresholds t = ProposeHsvThresholds(img.color, cv::Rect(290, 210, 60, 60));
  EXPECT_GT(t.h_min, t.h_max);  // wraps through 0
  cv::Mat hsv, mask;
  ThresholdHsv(img.color, t, &hsv, &mask);
  EXPECT_GT(Rates(cam, mask).first, 0.97);
}

TEST(HsvThresholds, RejectsBadRegionsAndBounds) {
  const cv::Mat img(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_THROW(ProposeHsvThresholds(img, cv::Rect(600, 400, 100, 100)), std::invalid_argument);
  EXPECT_THROW(ProposeHsvThresholds(img, cv::Rect(10, 10, 0, 5)), std::invalid_argument);
  HsvThresholds t;
  t.h_max = 180;
  EXPECT_THROW(t.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace femservo::perception

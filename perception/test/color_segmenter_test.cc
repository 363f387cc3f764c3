#include "perception/color_segmenter.h"

#include <cmath>

#include <gtest/gtest.h>

#include "perception/sample_scenes.h"
#include "perception/sim_camera.h"

namespace femservo::perception {
namespace {

struct CloudError {
  double mean;
  double max;
};

CloudError SphereError(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& c, double r) {
  double sum = 0, worst = 0;
  for (const Eigen::Vector3f& p : points) {
    const double e = std::abs((p.cast<double>() - c).norm() - r);
    sum += e;
    worst = std::max(worst, e);
  }
  return {sum / points.size(), worst};
}

TEST(ColorSegmenter, CloudLiesOnTheTrueSurfaceWithinTheNoise) {
  for (double distance : {0.5, 0.8}) {
    const Eigen::Vector3d centre(0.02, -0.01, distance + 0.1);
    SceneTruth scene = MakeSphereScene(centre, 0.1, {{0, 0, -1}, {0.5, -0.3, -1}}, {1, 2}, 0.03, 48, 96);
    SimCamera cam(SimCameraOptions{});
    const RgbdImage image = cam.Render(scene, 0, 0);
    ColorSegmenter seg(SegmenterOptions{});
    const SegmentedCloud cloud = seg.Segment(image);
    ASSERT_GT(cloud.points_C.size(), 200u);
    EXPECT_GT(cloud.raw_points, 0.8 * cloud.mask_pixels);
    const CloudError e = SphereError(cloud.points_C, centre, 0.1);
    // Sensor noise 1.5 mm (0.5 m) / 3.8 mm (0.8 m) std, reduced by the voxel averaging.
    const double sigma = 0.006 * distance * distance;
    std::printf("distance %.1f m: %zu points (%d raw), mean point-to-surface %.2f mm, max %.2f mm (noise std %.2f mm)\n",
                distance, cloud.points_C.size(), cloud.raw_points, 1e3 * e.mean, 1e3 * e.max, 1e3 * sigma);
    EXPECT_LT(e.mean, sigma);
    EXPECT_LT(e.max, 5.0 * sigma + 0.002);
  }
}

TEST(ColorSegmenter, BackgroundAndTagsAreNotObject) {
  SimCamera cam(SimCameraOptions{});
  const RgbdImage empty = cam.Render(SceneTruth{}, 0, 0);
  ColorSegmenter seg(SegmenterOptions{});
  EXPECT_EQ(seg.Segment(empty).points_C.size(), 0u);
  EXPECT_EQ(seg.Segment(empty).mask_pixels, 0);
  SceneTruth scene = MakeSphereScene({0, 0, 0.6}, 0.1, {{0, 0, -1}}, {3}, 0.04);
  seg.Segment(cam.Render(scene, 0, 0));
  EXPECT_EQ(seg.mask().at<uint8_t>(240, 320), 0);    // tag centre
  EXPECT_EQ(seg.mask().at<uint8_t>(240, 320 + 70), 255);
}

TEST(ColorSegmenter, RejectsBadOptions) {
  SegmenterOptions o;
  o.max_depth = 0.1;
  EXPECT_THROW(ColorSegmenter{o}, std::invalid_argument);
  o = SegmenterOptions{};
  o.thresholds.s_min = 300;
  EXPECT_THROW(ColorSegmenter{o}, std::invalid_argument);
}

}  // namespace
}  // namespace femservo::perception

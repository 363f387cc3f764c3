// The lens model of CameraIntrinsics, and the perception path through a
// distorted camera: points and feature points are made through the lens the
// frame declares, and the same frame read as a pinhole is measurably wrong.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "perception/apriltag_tracker.h"
#include "perception/camera_intrinsics.h"
#include "perception/color_segmenter.h"
#include "perception/pixel_rays.h"
#include "perception/sample_scenes.h"
#include "perception/sim_camera.h"

namespace femservo::perception {
namespace {

/// A wide-angle lens: ~40 px of barrel distortion in the image corners.
CameraIntrinsics Lens(const std::string& model) {
  CameraIntrinsics k;
  k.cx_px = 322.5;
  k.cy_px = 238.25;
  k.distortion_model = model;
  k.distortion << -0.28, 0.11, 0.0012, -0.0009, -0.02;
  return k;
}

TEST(CameraLens, ProjectIsOpenCvsProjectPointsAndNormalizeItsInverse) {
  const CameraIntrinsics k = Lens("brown_conrady");
  const cv::Matx33d K(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  const std::vector<double> D(k.distortion.data(), k.distortion.data() + 5);
  for (double a = -0.55; a <= 0.55; a += 0.1) {
    for (double b = -0.4; b <= 0.4; b += 0.1) {
      const Eigen::Vector3d p(a * 0.7, b * 0.7, 0.7);
      std::vector<cv::Point2d> cv_px;
      cv::projectPoints(std::vector<cv::Point3d>{{p.x(), p.y(), p.z()}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D,
                        cv_px);
      const Eigen::Vector2d px = k.Project(p);
      EXPECT_NEAR(px.x(), cv_px[0].x, 1e-9);
      EXPECT_NEAR(px.y(), cv_px[0].y, 1e-9);
      const Eigen::Vector3d back = k.BackProject(px.x(), px.y(), 0.7);
      EXPECT_LT((back - p).norm(), 1e-9) << a << " " << b;
    }
  }
}

TEST(CameraLens, InverseBrownConradyUndistortsDirectlyAndProjectsByIteration) {
  const CameraIntrinsics k = Lens("inverse_brown_conrady");
  for (int v = 0; v < 480; v += 40) {
    for (int u = 0; u < 640; u += 40) {
      const Eigen::Vector2d d((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px);
      const Eigen::Vector2d n = k.Normalize(u, v);
      EXPECT_LT((n - BrownConradyPolynomial(k.distortion, d)).norm(), 1e-12);
      const Eigen::Vector2d px = k.Project(Eigen::Vector3d(n.x(), n.y(), 1.0));
      EXPECT_NEAR(px.x(), u, 1e-6);
      EXPECT_NEAR(px.y(), v, 1e-6);
    }
  }
  EXPECT_FALSE(k.Pinhole().HasDistortion());
  EXPECT_TRUE(k.HasDistortion());
}

TEST(CameraLens, ConfigRefusesAnUnknownModel) {
  CameraIntrinsics k = Lens("fisheye");
  EXPECT_THROW(k.Validate(), std::invalid_argument);
  k = Lens("brown_conrady");
  k.distortion[1] = std::nan("");
  EXPECT_THROW(k.Validate(), std::invalid_argument);
}

TEST(CameraLens, PixelRaysAreTheLensNormalisedPoints) {
  const CameraIntrinsics k = Lens("brown_conrady");
  PixelRays rays;
  rays.Update(k);
  for (const auto& [u, v] : std::vector<std::pair<int, int>>{{0, 0}, {639, 479}, {320, 240}, {17, 400}}) {
    const Eigen::Vector2d n = k.Normalize(u, v);
    EXPECT_LT((rays.At(u, v).cast<double>() - n).norm(), 1e-6) << u << " " << v;
  }
  rays.Update(k.Pinhole());
  EXPECT_FLOAT_EQ(rays.At(0, 0).x(), static_cast<float>(-k.cx_px / k.fx_px));
}

/// A sphere with five tags, off the image centre where the lens bends most.
SceneTruth OffCentreScene() {
  const std::vector<Eigen::Vector3d> directions = {
      {0, 0, -1}, {0.5, 0, -1}, {-0.5, 0, -1}, {0, 0.5, -1}, {0, -0.5, -1}};
  return MakeSphereScene({0.15, 0.1, 0.52}, 0.09, directions, {0, 5, 12, 23, 42}, 0.028, 48, 96);
}

struct MarkerErrors {
  double worst = 0.0;  ///< m, over the valid ones
  int invalid = 0;
};

MarkerErrors Errors(const std::vector<MarkerMeasurement>& f, const SceneTruth& scene) {
  MarkerErrors e;
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i].valid) e.worst = std::max(e.worst, (f[i].p_C - scene.markers[i].p_CM).norm());
    else ++e.invalid;
  }
  return e;
}

TEST(CameraLens, FeaturePointsThroughADistortedLensMatchTheTruth) {
  SimCameraOptions o;
  o.intrinsics = Lens("brown_conrady");
  SimCamera cam(o);
  const SceneTruth scene = OffCentreScene();
  AprilTagTrackerOptions to;
  to.tag_size = 0.028;
  to.expected_ids = {0, 5, 12, 23, 42};
  AprilTagTracker tracker(to);
  RgbdImage image = cam.Render(scene, 0, 0);
  const std::vector<MarkerMeasurement> with_lens = tracker.Track(image);
  ASSERT_EQ(with_lens.size(), scene.markers.size());
  const MarkerErrors lens = Errors(with_lens, scene);
  image.intrinsics = image.intrinsics.Pinhole();  // the lens dropped, as before the model was carried
  const MarkerErrors pinhole = Errors(tracker.Track(image), scene);
  // Without the pose check, what the pinhole reading puts where: the centres
  // back-projected through the wrong rays.
  double pinhole_depth_only = 0.0;
  for (size_t i = 0; i < scene.markers.size(); ++i) {
    for (const TagDetection& t : tracker.Detect(image.color, image.intrinsics, 0.0)) {
      if (t.id != scene.markers[i].id) continue;
      const Eigen::Vector3d p =
          image.intrinsics.BackProject(t.centre_px.x(), t.centre_px.y(), scene.markers[i].p_CM.z());
      pinhole_depth_only = std::max(pinhole_depth_only, (p - scene.markers[i].p_CM).norm());
    }
  }
  std::printf(
      "worst marker error: %.2f mm through the lens; read as a pinhole %d of %zu refused (pose and depth "
      "disagree), the centres %.1f mm off at the true depth\n",
      1e3 * lens.worst, pinhole.invalid, scene.markers.size(), 1e3 * pinhole_depth_only);
  EXPECT_EQ(lens.invalid, 0);
  EXPECT_LT(lens.worst, 0.003);
  EXPECT_GT(pinhole.invalid, 0);
  EXPECT_GT(pinhole_depth_only, 0.008);
}

TEST(CameraLens, TagPoseThroughTheLensAgreesWithViSPsOnAPinhole) {
  // A lens with a negligible coefficient takes the OpenCV pose path; on a
  // pinhole image both paths must give the same pose.
  SimCamera cam(SimCameraOptions{});
  const SceneTruth scene = OffCentreScene();
  RgbdImage image = cam.Render(scene, 0, 0);
  AprilTagTracker tracker(AprilTagTrackerOptions{});
  const std::vector<TagDetection> visp = tracker.Detect(image.color, image.intrinsics, 0.028);
  CameraIntrinsics almost = image.intrinsics;
  almost.distortion_model = "brown_conrady";
  almost.distortion[0] = 1e-12;
  const std::vector<TagDetection> lens = tracker.Detect(image.color, almost, 0.028);
  ASSERT_EQ(visp.size(), lens.size());
  ASSERT_GE(visp.size(), 3u);
  for (size_t i = 0; i < visp.size(); ++i) {
    ASSERT_TRUE(visp[i].has_pose && lens[i].has_pose);
    EXPECT_LT((visp[i].centre_px - lens[i].centre_px).norm(), 1e-6);
    EXPECT_LT((visp[i].X_CT.translation() - lens[i].X_CT.translation()).norm(), 5e-4) << visp[i].id;
    const Eigen::AngleAxisd dR(visp[i].X_CT.linear().transpose() * lens[i].X_CT.linear());
    EXPECT_LT(dR.angle(), 0.02) << visp[i].id << " axis " << dR.axis().transpose();
  }
}

double MeanSphereError(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& c, double r) {
  double sum = 0.0;
  for (const Eigen::Vector3f& p : points) sum += std::abs((p.cast<double>() - c).norm() - r);
  return sum / static_cast<double>(points.size());
}

TEST(CameraLens, TheCloudThroughADistortedLensLiesOnTheSurface) {
  SimCameraOptions o;
  o.intrinsics = Lens("brown_conrady");
  SimCamera cam(o);
  const SceneTruth scene = OffCentreScene();
  RgbdImage image = cam.Render(scene, 0, 0);
  ColorSegmenter with_lens(SegmenterOptions{});
  const SegmentedCloud cloud = with_lens.Segment(image);
  ASSERT_GT(cloud.points_C.size(), 200u);
  const double lens_error = MeanSphereError(cloud.points_C, {0.15, 0.1, 0.52}, 0.09);
  image.intrinsics = image.intrinsics.Pinhole();
  ColorSegmenter as_pinhole(SegmenterOptions{});
  const double pinhole_error = MeanSphereError(as_pinhole.Segment(image).points_C, {0.15, 0.1, 0.52}, 0.09);
  std::printf("mean point-to-surface: %.2f mm through the lens, %.2f mm read as a pinhole\n", 1e3 * lens_error,
              1e3 * pinhole_error);
  EXPECT_LT(lens_error, 0.0015);
  EXPECT_GT(pinhole_error, 3.0 * lens_error);
}

}  // namespace
}  // namespace femservo::perception

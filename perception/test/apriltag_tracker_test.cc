#include "perception/apriltag_tracker.h"

#include <gtest/gtest.h>

#include "perception/sample_scenes.h"
#include "perception/sim_camera.h"

namespace femservo::perception {
namespace {

const std::vector<Eigen::Vector3d> kDirections = {{0, 0, -1}, {0.45, 0, -1}, {-0.45, 0, -1}, {0, 0.45, -1}, {0, -0.45, -1}};
const std::vector<int> kIds = {0, 5, 12, 23, 42};

AprilTagTrackerOptions Options(double tag_size) {
  AprilTagTrackerOptions o;
  o.tag_size = tag_size;
  o.expected_ids = kIds;
  return o;
}

TEST(AprilTagTracker, FeaturePointsWithin3mmAtHalfToOneMetre) {
  SimCamera cam(SimCameraOptions{});
  AprilTagTracker tracker(Options(0.03));
  for (double distance : {0.5, 0.75, 1.0}) {
    const Eigen::Vector3d centre(0.01, 0.02, distance + 0.12);
    const SceneTruth scene = MakeSphereScene(centre, 0.12, kDirections, kIds, 0.03, 48, 96);
    double worst = 0.0;
    for (int frame = 0; frame < 3; ++frame) {
      const std::vector<MarkerMeasurement> f = tracker.Track(cam.Render(scene, frame, 0));
      ASSERT_EQ(f.size(), kIds.size());
      for (size_t i = 0; i < f.size(); ++i) {
        EXPECT_EQ(f[i].id, kIds[i]);
        ASSERT_TRUE(f[i].valid) << "id " << kIds[i] << " at " << distance << " m";
        EXPECT_EQ(f[i].source, FeatureSource::kDepth);
        EXPECT_GT(f[i].quality, 0.3f);
        const double e = (f[i].p_C - scene.markers[i].p_CM).norm();
        worst = std::max(worst, e);
        EXPECT_LT(e, 0.003) << "id " << kIds[i] << " at " << distance << " m";
      }
    }
    std::printf("distance %.2f m: worst marker error %.2f mm\n", distance, 1e3 * worst);
  }
}

TEST(AprilTagTracker, HalfOccludedTagIsInvalidNotWrong) {
  SimCamera cam(SimCameraOptions{});
  AprilTagTracker tracker(Options(0.03));
  SceneTruth scene = MakeSphereScene({0, 0, 0.72}, 0.12, kDirections, kIds, 0.03, 48, 96);
  // A plate 5 cm in front of the first tag (at z 0.6) hiding its left half.
  const SurfaceMesh plate = MakeBox({-0.01, 0, 0.55}, {0.01, 0.02, 0.002}, 1);
  const int base = static_cast<int>(scene.mesh.vertices_C.size());
  for (const Eigen::Vector3f& v : plate.vertices_C) scene.mesh.vertices_C.push_back(v);
  for (const Eigen::Vector3i& t : plate.triangles) scene.mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  const std::vector<MarkerMeasurement> f = tracker.Track(cam.Render(scene, 0, 0));
  EXPECT_FALSE(f[0].valid);
  for (size_t i = 1; i < f.size(); ++i) {
    EXPECT_TRUE(f[i].valid) << kIds[i];
    EXPECT_LT((f[i].p_C - scene.markers[i].p_CM).norm(), 0.003);
  }
}

TEST(AprilTagTracker, LostTagsAreReportedInvalid) {
  SimCamera cam(SimCameraOptions{});
  AprilTagTrackerOptions o = Options(0.03);
  o.expected_ids = {0, 99};
  AprilTagTracker tracker(o);
  const SceneTruth scene = MakeSphereScene({0, 0, 0.72}, 0.12, kDirections, kIds, 0.03, 48, 96);
  const std::vector<MarkerMeasurement> f = tracker.Track(cam.Render(scene, 0, 0));
  ASSERT_EQ(f.size(), 2u);
  EXPECT_TRUE(f[0].valid);
  EXPECT_EQ(f[1].id, 99);
  EXPECT_FALSE(f[1].valid);
  EXPECT_EQ(f[1].source, FeatureSource::kNone);
}

TEST(AprilTagTracker, WithoutDepthTheTagPoseGivesTheCentre) {
  SimCamera cam(SimCameraOptions{});
  AprilTagTracker tracker(Options(0.03));
  const SceneTruth scene = MakeSphereScene({0, 0, 0.72}, 0.12, kDirections, kIds, 0.03, 48, 96);
  RgbdImage img = cam.Render(scene, 0, 0);
  img.depth.setTo(cv::Scalar(0));
  const std::vector<MarkerMeasurement> f = tracker.Track(img);
  for (size_t i = 0; i < f.size(); ++i) {
    ASSERT_TRUE(f[i].valid) << kIds[i];
    EXPECT_EQ(f[i].source, FeatureSource::kTagPose);
    EXPECT_LT(f[i].quality, 0.51f);
    // A 3 cm tag's pose at 0.6 m: its range error dominates, 1-2 % of the
    // distance (hence the low quality it is reported with).
    EXPECT_LT((f[i].p_C - scene.markers[i].p_CM).norm(), 0.015) << kIds[i];
  }
}

TEST(AprilTagTracker, RejectsBadOptions) {
  AprilTagTrackerOptions o = Options(0.0);
  EXPECT_THROW(AprilTagTracker{o}, std::invalid_argument);
  o = Options(0.03);
  o.expected_ids = {1, 1};
  EXPECT_THROW(AprilTagTracker{o}, std::invalid_argument);
}

}  // namespace
}  // namespace femservo::perception

namespace femservo::perception {
namespace {

/// A 20 mm tag on a sphere that recedes from 0.45 m to 1.1 m in 40 frames:
/// the farthest distance (and the smallest tag side) at which every frame
/// up to it measured the tag.
struct Reach {
  double distance = 0.0;
  double side_px = 0.0;
};

Reach RecedingTagReach(int search_frames) {
  SimCamera cam(SimCameraOptions{});
  AprilTagTrackerOptions o;
  o.tag_size = 0.02;
  o.expected_ids = {7};
  o.search_frames = search_frames;
  AprilTagTracker tracker(o);
  Reach reach;
  for (int i = 0; i < 40; ++i) {
    const double z = 0.45 + (1.1 - 0.45) * i / 39.0;
    const SceneTruth scene = MakeSphereScene({0.03, 0.02, z + 0.05}, 0.05, {{0, 0, -1}}, {7}, 0.02, 32, 64);
    const std::vector<MarkerMeasurement> f = tracker.Track(cam.Render(scene, i, 0));
    if (!f[0].valid || (f[0].p_C - scene.markers[0].p_CM).norm() > 0.005) break;
    reach = {z, 615.0 * 0.02 / z};
  }
  return reach;
}

TEST(AprilTagTracker, AMissedTagIsSearchedAgainAtFullResolutionWhereItWas) {
  const Reach decimated = RecedingTagReach(0);
  const Reach searched = RecedingTagReach(30);
  std::printf("20 mm tag, quad_decimate 1.5: measured to %.2f m (%.1f px) alone, to %.2f m (%.1f px) with the search\n",
              decimated.distance, decimated.side_px, searched.distance, searched.side_px);
  EXPECT_GE(searched.distance, 1.05);  // 11.7 px: just above min_side_px
  EXPECT_GT(searched.distance, decimated.distance + 0.1);
}

}  // namespace
}  // namespace femservo::perception

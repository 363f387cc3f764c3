// The tracker's mesh->cloud pairs against brute force, on the foam block
// 0.5 m in front of the camera.
#include "fem_server/tracking/point_cloud_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "fem_server/tracking/test/synthetic_scene.h"

namespace femservo::fem {
namespace {

using test::BlockScene;
using test::LoadBlockScene;
using test::SampleVisibleCloud;
using test::Shifted;

// Each visible node's mesh->cloud pair is its nearest cloud point, as brute
// force finds it, whichever search found it: the points binned near the
// surface, those outside that box compared one by one (a cloud wider than
// the model), or the grid of the whole cloud (a model far off, or more
// than a few hundred points outside the box).
TEST(MeshToCloudPairs, AreTheNearestCloudPoints) {
  const BlockScene scene = LoadBlockScene(0.5);
  const Eigen::Matrix3Xd zero_v = Eigen::Matrix3Xd::Zero(3, scene.mesh.num_nodes());
  auto make_tracker = [&](const TrackingParams& params) {
    return PointCloudTracker(scene.mesh.num_nodes(), scene.surface, params);
  };
  TrackingParams params;
  params.use_cloud_to_mesh = false;
  params.outlier_k = 1e6;  // no pair rejected: each node's pair is seen in the forces
  params.outlier_min_margin = params.max_distance;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> around(-0.08, 0.08);
  struct Case {
    Eigen::Vector3d shift;
    int scattered;  // extra points uniformly within 8 cm of the block's centre
  };
  for (const Case& c : {Case{{0, 0, 0}, 0}, Case{{0.004, -0.003, 0}, 0}, Case{{0.004, 0, 0.002}, 60},
                        Case{{0.02, 0.01, 0}, 0}, Case{{0.003, 0.002, 0}, 400}}) {
    PointCloudTracker tracker = make_tracker(params);
    Eigen::Matrix3Xf cloud = SampleVisibleCloud(Shifted(scene.p_CN, c.shift), scene.surface, 5000, 0.001, 23);
    const Eigen::Vector3d centre = scene.p_CN.rowwise().mean();
    cloud.conservativeResize(3, cloud.cols() + c.scattered);
    for (int k = 0; k < c.scattered; ++k) {
      cloud.col(cloud.cols() - 1 - k) = (centre + Eigen::Vector3d(around(rng), around(rng), around(rng))).cast<float>();
    }
    const TrackingOutput& out = tracker.Step(scene.p_CN, zero_v, cloud);
    ASSERT_GT(out.stats.visible_nodes, 50);
    int paired = 0;
    for (int i : tracker.visibility().visible_nodes()) {
      double brute_sq = std::numeric_limits<double>::infinity();
      for (int k = 0; k < cloud.cols(); ++k) {
        brute_sq = std::min(brute_sq, (cloud.col(k).cast<double>() - scene.p_CN.col(i)).squaredNorm());
      }
      const Eigen::Vector3d pull = out.forces.segment<3>(3 * i) / params.stiffness;
      if (brute_sq > params.max_distance * params.max_distance) {
        EXPECT_EQ(pull.norm(), 0.0) << "node " << i;
        continue;
      }
      ++paired;
      EXPECT_NEAR(pull.squaredNorm(), brute_sq, 1e-12) << "node " << i << ", shift " << c.shift.transpose()
                                                       << ", scattered " << c.scattered;
    }
    EXPECT_EQ(paired, out.stats.mesh_to_cloud);
  }
  // The edge node farthest along x, with the cloud cleared around it but
  // for one point beyond the visible surface's box (cells are about 2.5 mm
  // here): its nearest point lies outside the near grid.
  PointCloudTracker tracker = make_tracker(params);
  tracker.Step(scene.p_CN, zero_v, SampleVisibleCloud(scene.p_CN, scene.surface, 5000, 0.001, 29));
  const std::vector<int>& visible = tracker.visibility().visible_nodes();
  const int edge = *std::max_element(visible.begin(), visible.end(), [&](int a, int b) {
    return scene.p_CN(0, a) < scene.p_CN(0, b);
  });
  double box_max_x = -std::numeric_limits<double>::infinity();
  for (int i : tracker.visibility().visible_triangle_nodes()) box_max_x = std::max(box_max_x, scene.p_CN(0, i));
  Eigen::Vector3d lone = scene.p_CN.col(edge);
  lone(0) = box_max_x + 0.0045;
  const double lone_distance = (lone - scene.p_CN.col(edge)).norm();
  ASSERT_LT(lone_distance, 0.008);
  const Eigen::Matrix3Xf sampled = SampleVisibleCloud(scene.p_CN, scene.surface, 5000, 0.001, 29);
  Eigen::Matrix3Xf cloud(3, sampled.cols() + 1);
  int kept = 0;
  for (int k = 0; k < sampled.cols(); ++k) {
    if ((sampled.col(k).cast<double>() - scene.p_CN.col(edge)).norm() < lone_distance + 0.002) continue;
    cloud.col(kept++) = sampled.col(k);
  }
  cloud.col(kept++) = lone.cast<float>();
  const TrackingOutput& out = tracker.Step(scene.p_CN, zero_v, cloud.leftCols(kept));
  const Eigen::Vector3d pull = out.forces.segment<3>(3 * edge) / params.stiffness;
  EXPECT_NEAR((scene.p_CN.col(edge) + pull - lone).norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace femservo::fem

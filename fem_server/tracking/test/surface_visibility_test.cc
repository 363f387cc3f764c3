// Visibility of the model surface from the camera: back faces and occluded
// faces are out.
#include "fem_server/tracking/surface_visibility.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "fem_server/tracking/test/synthetic_scene.h"

namespace femservo::fem {
namespace {

TEST(SurfaceVisibility, SeesOnlyTheFaceTowardTheCamera) {
  const test::BlockScene scene = test::LoadBlockScene(0.5);
  SurfaceVisibility visibility(scene.mesh.num_nodes(), scene.surface, TrackingParams{});
  visibility.Compute(scene.p_CN);
  ASSERT_FALSE(visibility.visible_triangles().empty());
  // Every visible triangle faces the camera; here (the block centred on the
  // optical axis) they are exactly the front face z_C = 0.5.
  for (int t : visibility.visible_triangles()) {
    const Eigen::Vector3d a = scene.p_CN.col(scene.surface.triangles(0, t));
    const Eigen::Vector3d b = scene.p_CN.col(scene.surface.triangles(1, t));
    const Eigen::Vector3d c = scene.p_CN.col(scene.surface.triangles(2, t));
    EXPECT_LT((b - a).cross(c - a).dot(a + b + c), 0.0) << "triangle " << t;
  }
  int front_triangles = 0;
  for (int t = 0; t < scene.surface.triangles.cols(); ++t) {
    bool front = true;
    for (int k = 0; k < 3; ++k)
      front &= std::abs(scene.p_CN(2, scene.surface.triangles(k, t)) - 0.5) < 1e-9;
    front_triangles += front;
    EXPECT_EQ(static_cast<bool>(visibility.triangle_visible()[t]), front) << "triangle " << t;
  }
  EXPECT_EQ(static_cast<int>(visibility.visible_triangles().size()), front_triangles);
  int front_nodes = 0;
  for (int i : scene.surface.surface_nodes) {
    const bool front = std::abs(scene.p_CN(2, i) - 0.5) < 1e-9;
    front_nodes += front;
    EXPECT_EQ(static_cast<bool>(visibility.node_visible()[i]), front) << "node " << i;
  }
  EXPECT_EQ(static_cast<int>(visibility.visible_nodes().size()), front_nodes);
}

TEST(SurfaceVisibility, SeesTwoFacesOfATurnedBlockButNotTheBack) {
  const test::BlockScene scene = test::LoadBlockScene(0.5);
  // Turn the block -35 degrees about the vertical axis through its centre:
  // the front face and the end face x_M = 0 (now toward the camera) show.
  const Eigen::Vector3d centre(0, 0, 0.52);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(-35 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Matrix3Xd p_CN = scene.p_CN;
  for (int i = 0; i < p_CN.cols(); ++i) p_CN.col(i) = R * (scene.p_CN.col(i) - centre) + centre;
  SurfaceVisibility visibility(scene.mesh.num_nodes(), scene.surface, TrackingParams{});
  visibility.Compute(p_CN);
  // Count visible triangles by the face of the block they lie on (in M).
  int front = 0, end = 0, other = 0;
  for (int t : visibility.visible_triangles()) {
    bool on_front = true, on_end = true;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p_M = scene.mesh.nodes.col(scene.surface.triangles(k, t));
      on_front &= std::abs(p_M(2) - 0.04) < 1e-9;
      on_end &= std::abs(p_M(0)) < 1e-9;
    }
    front += on_front;
    end += on_end;
    other += !on_front && !on_end;
  }
  EXPECT_GT(front, 40);
  EXPECT_GT(end, 10);
  EXPECT_EQ(other, 0);  // not the bottom, the sides nor the far end
}

TEST(SurfaceVisibility, HidesAFacingSurfaceBehindAnother) {
  // Two blocks on the optical axis, the second 0.1 m behind the first: its
  // front face faces the camera but is hidden by the first block.
  const test::BlockScene scene = test::LoadBlockScene(0.5);
  const int n = scene.mesh.num_nodes();
  const int t = static_cast<int>(scene.surface.triangles.cols());
  Eigen::Matrix3Xd p_CN(3, 2 * n);
  p_CN.leftCols(n) = scene.p_CN;
  p_CN.rightCols(n) = scene.p_CN.colwise() + Eigen::Vector3d(0, 0, 0.1);
  SurfaceMesh both;
  both.triangles.resize(3, 2 * t);
  both.triangles.leftCols(t) = scene.surface.triangles;
  both.triangles.rightCols(t) = scene.surface.triangles.array() + n;
  SurfaceVisibility visibility(2 * n, both, TrackingParams{});
  visibility.Compute(p_CN);
  ASSERT_FALSE(visibility.visible_nodes().empty());
  for (int i : visibility.visible_nodes()) EXPECT_LT(i, n) << "a node of the hidden block";
  for (int k : visibility.visible_triangles()) EXPECT_LT(k, t) << "a triangle of the hidden block";
  // Alone, the second block's front face is visible.
  SurfaceVisibility alone(n, scene.surface, TrackingParams{});
  alone.Compute(p_CN.rightCols(n));
  EXPECT_FALSE(alone.visible_nodes().empty());
}

TEST(SurfaceVisibility, SeesNothingBehindTheCameraAndChecksSizes) {
  const test::BlockScene scene = test::LoadBlockScene(-0.5);
  SurfaceVisibility visibility(scene.mesh.num_nodes(), scene.surface, TrackingParams{});
  visibility.Compute(scene.p_CN);
  EXPECT_TRUE(visibility.visible_triangles().empty());
  EXPECT_TRUE(visibility.visible_nodes().empty());
  EXPECT_THROW(visibility.Compute(scene.p_CN.leftCols(10)), std::invalid_argument);
  EXPECT_THROW(SurfaceVisibility(10, scene.surface, TrackingParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace femservo::fem

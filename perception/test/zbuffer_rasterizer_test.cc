#include "perception/zbuffer_rasterizer.h"

#include <cmath>

#include <gtest/gtest.h>

#include "perception/sample_scenes.h"

namespace femservo::perception {
namespace {

SurfaceMesh Quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  SurfaceMesh m;
  for (const Eigen::Vector3d& p : {a, b, c, d}) m.vertices_C.push_back(p.cast<float>());
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST(ZBufferRasterizer, FrontoParallelPlaneHasExactDepth) {
  ZBufferRasterizer r(D435Intrinsics());
  r.DrawMesh(Quad({-0.1, -0.1, 0.5}, {0.1, -0.1, 0.5}, {0.1, 0.1, 0.5}, {-0.1, 0.1, 0.5}));
  EXPECT_FLOAT_EQ(r.depth().at<float>(240, 320), 0.5f);
  EXPECT_GE(r.triangle().at<int32_t>(240, 320), 0);
  // The square spans +-0.1 * 615 / 0.5 = +-123 px about the centre.
  EXPECT_FLOAT_EQ(r.depth().at<float>(240, 320 + 122), 0.5f);
  EXPECT_TRUE(std::isinf(r.depth().at<float>(240, 320 + 124)));
  EXPECT_EQ(r.triangle().at<int32_t>(10, 10), -1);
}

TEST(ZBufferRasterizer, TiltedPlaneDepthIsPerspectiveCorrect) {
  const CameraIntrinsics k = D435Intrinsics();
  ZBufferRasterizer r(k);
  // Plane z = 0.5 + 0.5 x.
  auto z_at = [](double x) { return 0.5 + 0.5 * x; };
  r.DrawMesh(Quad({-0.2, -0.2, z_at(-0.2)}, {0.2, -0.2, z_at(0.2)}, {0.2, 0.2, z_at(0.2)}, {-0.2, 0.2, z_at(-0.2)}));
  for (int u : {200, 260, 320, 390, 450}) {
    // Ray x = (u - cx) z / fx meets the plane at z = 0.5 / (1 - 0.5 (u - cx) / fx).
    const double expected = 0.5 / (1.0 - 0.5 * (u - k.cx_px) / k.fx_px);
    EXPECT_NEAR(r.depth().at<float>(250, u), expected, 1e-6) << "u " << u;
  }
}

TEST(ZBufferRasterizer, NearestSurfaceWins) {
  ZBufferRasterizer r(D435Intrinsics());
  SurfaceMesh far = Quad({-0.1, -0.1, 0.8}, {0.1, -0.1, 0.8}, {0.1, 0.1, 0.8}, {-0.1, 0.1, 0.8});
  SurfaceMesh near = Quad({-0.02, -0.02, 0.6}, {0.02, -0.02, 0.6}, {0.02, 0.02, 0.6}, {-0.02, 0.02, 0.6});
  r.DrawMesh(near);
  const int near_tri = r.triangle().at<int32_t>(240, 320);
  r.DrawMesh(far);  // drawn after, behind: must not overwrite
  EXPECT_FLOAT_EQ(r.depth().at<float>(240, 320), 0.6f);
  EXPECT_EQ(r.triangle().at<int32_t>(240, 320), near_tri);
  EXPECT_FLOAT_EQ(r.depth().at<float>(240, 320 + 60), 0.8f);
}

TEST(ZBufferRasterizer, SphereSilhouetteHasTheRightArea) {
  const CameraIntrinsics k = D435Intrinsics();
  ZBufferRasterizer r(k);
  const double d = 0.6, radius = 0.1;
  r.DrawMesh(MakeUvSphere({0, 0, d}, radius, 48, 96));
  const int pixels = cv::countNonZero(r.triangle() >= 0);
  // The silhouette of a sphere on the axis: a disc of radius f r / sqrt(d^2 - r^2).
  const double r_px = k.fx_px * radius / std::sqrt(d * d - radius * radius);
  EXPECT_NEAR(pixels, M_PI * r_px * r_px, 0.02 * M_PI * r_px * r_px);
  EXPECT_NEAR(r.depth().at<float>(240, 320), d - radius, 2e-4);  // faceting sag < 0.2 mm
}

}  // namespace
}  // namespace femservo::perception

#include "fem_server/mesh/surface.h"

#include <gtest/gtest.h>

#include "fem_server/mesh/mesh_geometry.h"
#include "fem_server/mesh/test/test_meshes.h"

namespace femservo::fem {
namespace {

TEST(ExtractSurface, SingleTetHasFourOutwardFaces) {
  const TetMesh mesh = test::UnitTet();
  const SurfaceMesh surface = ExtractSurface(mesh);
  ASSERT_EQ(surface.triangles.cols(), 4);
  EXPECT_EQ(surface.surface_nodes, (std::vector<int>{0, 1, 2, 3}));
  const Eigen::Matrix3Xd normals = FaceNormals(mesh.nodes, surface);
  const Eigen::Vector3d centroid = mesh.nodes.rowwise().mean();
  for (int t = 0; t < 4; ++t) {
    const Eigen::Vector3d p_face =
        (mesh.nodes.col(surface.triangles(0, t)) + mesh.nodes.col(surface.triangles(1, t)) +
         mesh.nodes.col(surface.triangles(2, t))) /
        3.0;
    EXPECT_GT(normals.col(t).dot(p_face - centroid), 0.0) << "face " << t;
    EXPECT_NEAR(normals.col(t).norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR(SurfaceSignedVolume(mesh.nodes, surface), 1.0 / 6.0, 1e-15);
}

TEST(ExtractSurface, CubeBoundaryIsClosedAndEnclosesTheTetVolume) {
  const TetMesh mesh = test::KuhnCube(3, 0.06);
  const SurfaceMesh surface = ExtractSurface(mesh);
  // 6 faces x 3 x 3 squares x 2 triangles; 4^3 - 2^3 boundary nodes.
  EXPECT_EQ(surface.triangles.cols(), 6 * 9 * 2);
  EXPECT_EQ(surface.surface_nodes.size(), 64u - 8u);
  const double volume = MeshVolume(mesh);
  EXPECT_NEAR(volume, 0.06 * 0.06 * 0.06, 1e-18);
  EXPECT_NEAR(SurfaceSignedVolume(mesh.nodes, surface), volume, 1e-12 * volume);
  // Face normals of the cube point along +-x, +-y, +-z, away from its centre.
  const Eigen::Matrix3Xd normals = FaceNormals(mesh.nodes, surface);
  for (int t = 0; t < surface.triangles.cols(); ++t) {
    const Eigen::Vector3d p =
        mesh.nodes.col(surface.triangles(0, t)) - Eigen::Vector3d::Constant(0.03);
    EXPECT_NEAR(normals.col(t).cwiseAbs().maxCoeff(), 1.0, 1e-12);
    EXPECT_GT(normals.col(t).dot(p), 0.0);
  }
}

TEST(ExtractSurface, OrientsFacesOfAnInvertedTetOutward) {
  TetMesh mesh = test::UnitTet();
  std::swap(mesh.tets(0, 0), mesh.tets(1, 0));
  const SurfaceMesh surface = ExtractSurface(mesh);
  EXPECT_NEAR(SurfaceSignedVolume(mesh.nodes, surface), 1.0 / 6.0, 1e-15);
}

TEST(VertexNormals, AreUnitOnTheSurfaceAndZeroInside) {
  const TetMesh mesh = test::KuhnCube(2);
  const SurfaceMesh surface = ExtractSurface(mesh);
  const Eigen::Matrix3Xd normals = VertexNormals(mesh.nodes, surface);
  ASSERT_EQ(normals.cols(), mesh.num_nodes());
  const int centre = 1 + 3 * (1 + 3 * 1);
  EXPECT_EQ(normals.col(centre).norm(), 0.0);
  for (const int v : surface.surface_nodes) {
    EXPECT_NEAR(normals.col(v).norm(), 1.0, 1e-12);
    // Outward: along the direction from the cube centre.
    EXPECT_GT(normals.col(v).dot(mesh.nodes.col(v) - mesh.nodes.col(centre)), 0.0);
  }
  // The centre of the top face has the normal +z.
  const int top = 1 + 3 * (1 + 3 * 2);
  EXPECT_NEAR((normals.col(top) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(FaceNormals, RejectsIndicesOutsideThePositions) {
  const TetMesh mesh = test::UnitTet();
  const SurfaceMesh surface = ExtractSurface(mesh);
  const Eigen::Matrix3Xd too_few = mesh.nodes.leftCols(3);
  EXPECT_THROW(FaceNormals(too_few, surface), std::invalid_argument);
  EXPECT_THROW(SurfaceSignedVolume(too_few, surface), std::invalid_argument);
}

}  // namespace
}  // namespace femservo::fem

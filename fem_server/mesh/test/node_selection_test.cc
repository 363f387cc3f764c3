#include "fem_server/mesh/node_selection.h"

#include <gtest/gtest.h>

#include "fem_server/mesh/mesh_validation.h"
#include "fem_server/mesh/test/test_meshes.h"

namespace femservo::fem {
namespace {

// KuhnCube(2, 0.1): nodes on a 3 x 3 x 3 grid of spacing 0.05 m, node
// (i, j, k) has index i + 3 j + 9 k.
int Node(int i, int j, int k) { return i + 3 * (j + 3 * k); }

TEST(SelectNodesInBox, SelectsTheClosedBox) {
  const TetMesh mesh = test::KuhnCube(2, 0.1);
  const std::vector<int> bottom = SelectNodesInBox(mesh, Eigen::Vector3d(-1e-9, -1e-9, -1e-9),
                                                   Eigen::Vector3d(0.1 + 1e-9, 0.1 + 1e-9, 1e-9));
  EXPECT_EQ(bottom, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  const std::vector<int> corner =
      SelectNodesInBox(mesh, Eigen::Vector3d(0.04, 0.04, 0.04), Eigen::Vector3d(0.2, 0.2, 0.2));
  EXPECT_EQ(corner.size(), 8u);
  EXPECT_EQ(corner.front(), Node(1, 1, 1));
  EXPECT_THROW(SelectNodesInBox(mesh, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 1)),
               std::invalid_argument);
}

TEST(SelectNodesOnPlane, UsesTheSignedDistanceWithinTolerance) {
  const TetMesh mesh = test::KuhnCube(2, 0.1);
  // The plane x = 0.1 (the end face), normal of any length.
  const std::vector<int> end = SelectNodesOnPlane(mesh, Eigen::Vector3d(0.1, 0.0, 0.0),
                                                  Eigen::Vector3d(-3.0, 0.0, 0.0), 1e-9);
  ASSERT_EQ(end.size(), 9u);
  for (const int i : end) EXPECT_DOUBLE_EQ(mesh.nodes(0, i), 0.1);
  // The diagonal plane x = y catches the 9 nodes with i = j.
  const std::vector<int> diagonal =
      SelectNodesOnPlane(mesh, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, -1, 0), 1e-9);
  EXPECT_EQ(diagonal.size(), 9u);
  // A tolerance of one grid step catches the neighbouring layer too.
  EXPECT_EQ(SelectNodesOnPlane(mesh, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::UnitX(), 0.0501)
                .size(),
            18u);
  EXPECT_THROW(SelectNodesOnPlane(mesh, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1e-9),
               std::invalid_argument);
  EXPECT_THROW(SelectNodesOnPlane(mesh, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), -1.0),
               std::invalid_argument);
}

TEST(SelectNearestNodes, FindsTheNearestNodeOfEachPoint) {
  const TetMesh mesh = test::KuhnCube(2, 0.1);
  Eigen::Matrix3Xd points(3, 3);
  points << 0.051, 0.099, 0.049,
            0.049, 0.001, 0.051,
            0.052, 0.098, 0.052;
  // The first and the last point share the centre node.
  EXPECT_EQ(SelectNearestNodes(mesh, points),
            (std::vector<int>{Node(1, 1, 1), Node(2, 0, 2)}));
}

TEST(SelectNodes, AppliesConfigRulesAndSurfaceOnly) {
  const TetMesh mesh = test::KuhnCube(2, 0.1);
  NodeSelection nearest;
  nearest.kind = NodeSelection::Kind::kNearest;
  nearest.points = Eigen::Vector3d(0.05, 0.05, 0.06);
  EXPECT_EQ(SelectNodes(mesh, nearest), std::vector<int>{Node(1, 1, 1)});
  nearest.surface_only = true;  // the centre is interior: the top centre is next
  EXPECT_EQ(SelectNodes(mesh, nearest), std::vector<int>{Node(1, 1, 2)});

  NodeSelection ids;
  ids.ids = {26, 3, 3, 13};
  EXPECT_EQ(SelectNodes(mesh, ids), (std::vector<int>{3, 13, 26}));
  ids.surface_only = true;
  EXPECT_EQ(SelectNodes(mesh, ids), (std::vector<int>{3, 26}));
  ids.ids = {27};
  EXPECT_THROW(SelectNodes(mesh, ids), std::invalid_argument);

  NodeSelection box;
  box.kind = NodeSelection::Kind::kBox;
  box.box_min = Eigen::Vector3d(1, 1, 1);
  EXPECT_THROW(SelectNodes(mesh, box), std::invalid_argument);
  NodeSelection no_points;
  no_points.kind = NodeSelection::Kind::kNearest;
  EXPECT_THROW(SelectNodes(mesh, no_points), std::invalid_argument);
}

TEST(AddNodeGroups, BuildsGroupsThatValidate) {
  TetMesh mesh = test::KuhnCube(2, 0.1);
  NodeSelection bottom;
  bottom.kind = NodeSelection::Kind::kPlane;
  bottom.plane_normal = Eigen::Vector3d::UnitZ();
  NodeSelection end;
  end.kind = NodeSelection::Kind::kBox;
  end.box_min = Eigen::Vector3d(0.1, 0.0, 0.05);
  end.box_max = Eigen::Vector3d(0.1, 0.1, 0.1);
  NodeSelection marker;
  marker.kind = NodeSelection::Kind::kIds;
  marker.ids = {Node(0, 1, 2)};
  AddNodeGroups({{"static", {bottom}}, {"manipulated", {end}}, {"feature", {marker, marker}}},
                &mesh);
  EXPECT_EQ(mesh.node_groups.at("static").size(), 9u);
  EXPECT_EQ(mesh.node_groups.at("manipulated").size(), 6u);
  EXPECT_EQ(mesh.node_groups.at("feature"), std::vector<int>{Node(0, 1, 2)});
  MeshValidationOptions options;
  options.required_groups = {"static", "manipulated", "feature"};
  EXPECT_NO_THROW(ValidateMesh(mesh, options));

  NodeSelection bad;
  bad.kind = NodeSelection::Kind::kPlane;
  bad.plane_normal.setZero();
  try {
    AddNodeGroups({{"static", {bottom, bad}}}, &mesh);
    ADD_FAILURE() << "accepted a zero normal";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("group 'static', selection 1"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace femservo::fem

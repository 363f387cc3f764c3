#include "fem_server/mesh/mesh_validation.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "fem_server/mesh/mesh_error.h"
#include "fem_server/mesh/test/test_meshes.h"

namespace femservo::fem {
namespace {

// Expects ValidateMesh to throw `defect` with a message containing each of
// `parts`.
void ExpectDefect(const TetMesh& mesh, MeshDefect defect, const std::vector<std::string>& parts,
                  const MeshValidationOptions& options = {}) {
  try {
    ValidateMesh(mesh, options);
    ADD_FAILURE() << "ValidateMesh accepted the mesh";
  } catch (const MeshValidationError& e) {
    EXPECT_EQ(e.defect(), defect) << e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << part << "' not in: " << e.what();
    }
  }
}

// Two unit-corner tets meeting only at node 0 (one of them mirrored through
// the origin), or along the edge 0-1 (if `share_edge`).
TetMesh TwoTetsTouching(bool share_edge) {
  TetMesh mesh;
  mesh.nodes.resize(3, share_edge ? 6 : 7);
  if (share_edge) {
    mesh.nodes << 0, 1, 0, 0, 0, 0,
                  0, 0, 1, 0, -1, 0,
                  0, 0, 0, 1, 0, -1;
    mesh.tets.resize(4, 2);
    mesh.tets << 0, 0,
                 1, 1,
                 2, 4,
                 3, 5;
  } else {
    mesh.nodes << 0, 1, 0, 0, -1, 0, 0,
                  0, 0, 1, 0, 0, -1, 0,
                  0, 0, 0, 1, 0, 0, -1;
    mesh.tets.resize(4, 2);
    mesh.tets << 0, 0,
                 1, 4,
                 2, 5,
                 3, 6;
  }
  for (int e = 0; e < 2; ++e) {
    if (TetSignedVolume(mesh.nodes, mesh, e) < 0) std::swap(mesh.tets(2, e), mesh.tets(3, e));
  }
  return mesh;
}

TEST(ValidateMesh, AcceptsAValidMeshWithGroups) {
  TetMesh mesh = test::KuhnCube(2);
  mesh.node_groups["static"] = {0, 1, 2};
  mesh.node_groups["manipulated"] = {24, 25, 26};
  MeshValidationOptions options;
  options.required_groups = {"static", "manipulated"};
  EXPECT_NO_THROW(ValidateMesh(mesh, options));
}

TEST(ValidateMesh, RejectsAMeshWithoutTets) {
  TetMesh mesh;
  mesh.nodes = Eigen::Matrix3Xd::Zero(3, 4);
  ExpectDefect(mesh, MeshDefect::kNoTetrahedra, {"TetMesh", "no tetrahedra"});
}

TEST(ValidateMesh, RejectsAMissingNodeNamingTheElement) {
  TetMesh mesh = test::KuhnCube(1);
  mesh.tets(2, 4) = 8;  // the cube has nodes 0..7
  ExpectDefect(mesh, MeshDefect::kBadNodeIndex, {"element 5 (index 4)", "node index 8"});
  mesh.tets(2, 4) = -1;
  ExpectDefect(mesh, MeshDefect::kBadNodeIndex, {"element 5", "node index -1"});
}

TEST(ValidateMesh, RejectsNonFiniteCoordinates) {
  TetMesh mesh = test::KuhnCube(1);
  mesh.nodes(1, 6) = std::numeric_limits<double>::quiet_NaN();
  ExpectDefect(mesh, MeshDefect::kNonFiniteNode, {"node 7 (index 6)", "not finite"});
}

TEST(ValidateMesh, RejectsADuplicateNodeInATet) {
  TetMesh mesh = test::KuhnCube(1);
  mesh.tets(3, 2) = mesh.tets(1, 2);
  ExpectDefect(mesh, MeshDefect::kDuplicateNode,
               {"element 3 (index 2)", "node " + std::to_string(mesh.tets(1, 2) + 1), "twice"});
}

TEST(ValidateMesh, RejectsADegenerateTet) {
  TetMesh mesh = test::UnitTet();
  mesh.nodes(2, 3) = 1e-9;  // the apex almost in the base plane
  ExpectDefect(mesh, MeshDefect::kDegenerateTet, {"element 1", "degenerate"});
  // Relative, not absolute: a tiny but well-shaped tet is fine.
  TetMesh tiny = test::UnitTet();
  tiny.nodes *= 1e-6;
  EXPECT_NO_THROW(ValidateMesh(tiny));
}

TEST(ValidateMesh, RejectsAnInvertedTet) {
  TetMesh mesh = test::KuhnCube(1);
  std::swap(mesh.tets(0, 3), mesh.tets(1, 3));
  ExpectDefect(mesh, MeshDefect::kInvertedTet, {"element 4 (index 3)", "inverted"});
}

TEST(ValidateMesh, RejectsANodeUsedByNoTet) {
  TetMesh mesh = test::UnitTet();
  mesh.nodes.conservativeResize(3, 5);
  mesh.nodes.col(4) << 2, 2, 2;
  ExpectDefect(mesh, MeshDefect::kUnusedNode, {"node 5 (index 4)", "not used"});
}

TEST(ValidateMesh, RejectsAFaceSharedByThreeTets) {
  TetMesh mesh;
  mesh.nodes.resize(3, 6);
  mesh.nodes << 0, 1, 0, 0.2, 0.2, 0.3,
                0, 0, 1, 0.2, 0.2, 0.3,
                0, 0, 0, 1, -1, 2;
  mesh.tets.resize(4, 3);
  mesh.tets << 0, 0, 0,
               1, 2, 1,
               2, 1, 2,
               3, 4, 5;
  ExpectDefect(mesh, MeshDefect::kOversharedFace,
               {"face (nodes 1, 2, 3)", "shared by 3", "element 1", "element 2", "element 3"});
}

TEST(ValidateMesh, RejectsTetsTouchingAlongAnEdge) {
  ExpectDefect(TwoTetsTouching(true), MeshDefect::kNonManifoldSurface,
               {"boundary edge (nodes 1, 2)", "used by 4", "non-manifold"});
}

TEST(ValidateMesh, RejectsTetsTouchingAtAVertex) {
  ExpectDefect(TwoTetsTouching(false), MeshDefect::kNonManifoldSurface,
               {"node 1 (index 0)", "2 separate fans", "non-manifold"});
  MeshValidationOptions no_surface;
  no_surface.check_surface = false;
  EXPECT_NO_THROW(ValidateMesh(TwoTetsTouching(false), no_surface));
}

TEST(ValidateMesh, RejectsANodeBothStaticAndManipulated) {
  TetMesh mesh = test::KuhnCube(1);
  mesh.node_groups["static"] = {0, 1, 2, 3};
  mesh.node_groups["manipulated"] = {3, 7};
  ExpectDefect(mesh, MeshDefect::kOverlappingGroups,
               {"node 4 (index 3)", "'manipulated'", "'static'"});
  // Feature nodes may be anywhere by default.
  mesh.node_groups["manipulated"] = {7};
  mesh.node_groups["feature"] = {3, 7};
  EXPECT_NO_THROW(ValidateMesh(mesh));
}

TEST(ValidateMesh, RejectsMissingOrEmptyRequiredGroups) {
  TetMesh mesh = test::KuhnCube(1);
  MeshValidationOptions options;
  options.required_groups = {"feature"};
  ExpectDefect(mesh, MeshDefect::kEmptyGroup, {"'feature'", "missing"}, options);
  mesh.node_groups["feature"] = {};
  ExpectDefect(mesh, MeshDefect::kEmptyGroup, {"'feature'", "empty"}, options);
}

TEST(ValidateMesh, RejectsBadGroupIndices) {
  TetMesh mesh = test::KuhnCube(1);
  mesh.node_groups["feature"] = {3, 8};
  ExpectDefect(mesh, MeshDefect::kBadGroup, {"'feature'", "node index 8"});
  mesh.node_groups["feature"] = {3, 1};
  ExpectDefect(mesh, MeshDefect::kBadGroup, {"'feature'", "sorted"});
}

TEST(ValidateMesh, NamesFileTagsAndSourceWhenGiven) {
  TetMesh mesh = test::KuhnCube(1);
  std::swap(mesh.tets(0, 3), mesh.tets(1, 3));
  MeshValidationOptions options;
  options.source = "block.msh";
  options.tet_tags = {11, 12, 13, 14, 15, 16};
  options.node_tags = {101, 102, 103, 104, 105, 106, 107, 108};
  ExpectDefect(mesh, MeshDefect::kInvertedTet, {"block.msh: element 14: inverted", "nodes 10"},
               options);
  options.tet_tags = {1};
  EXPECT_THROW(ValidateMesh(mesh, options), std::invalid_argument);
}

}  // namespace
}  // namespace femservo::fem

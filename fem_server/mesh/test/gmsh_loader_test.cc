#include "fem_server/mesh/gmsh_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fem_server/mesh/group_names.h"
#include "fem_server/mesh/mesh_error.h"
#include "fem_server/mesh/mesh_geometry.h"
#include "fem_server/mesh/surface.h"
#include "fem_server/mesh/test/temp_dir.h"

namespace femservo::fem {
namespace {

const std::string kObjects = std::string(FEMSERVO_SOURCE_DIR) + "/fem_server/objects/";

struct ReferenceObject {
  std::string name;
  int paper_nodes;        // the paper's mesh size for this kind of object
  double nominal_volume;  // m^3, of the CAD shape
  double volume_rtol;     // the mesh is polyhedral: curved faces lose volume
};

void CheckReferenceObject(const ReferenceObject& object) {
  SCOPED_TRACE(object.name);
  MeshLoadOptions options;
  options.required_groups = {kStaticGroup, kManipulatedGroup, kFeatureGroup};
  const TetMesh mesh = LoadGmsh(kObjects + object.name + ".msh", options);
  EXPECT_NEAR(mesh.num_nodes(), object.paper_nodes, 0.1 * object.paper_nodes);
  for (const char* group : {kStaticGroup, kManipulatedGroup, kFeatureGroup}) {
    EXPECT_FALSE(mesh.node_groups.at(group).empty()) << group;
  }
  EXPECT_EQ(mesh.node_groups.at(kFeatureGroup).size(), 3u);
  EXPECT_EQ(mesh.node_groups.at("feature_1").size(), 1u);
  EXPECT_EQ(mesh.node_groups.at("object").size(), static_cast<size_t>(mesh.num_nodes()));
  double volume = 0.0;
  for (int e = 0; e < mesh.num_tets(); ++e) {
    const double v = TetSignedVolume(mesh.nodes, mesh, e);
    EXPECT_GT(v, 0.0) << "tet " << e;
    volume += v;
  }
  EXPECT_NEAR(volume, object.nominal_volume, object.volume_rtol * object.nominal_volume);
  // Closed (ValidateMesh passed), outward: the surface encloses the tets.
  const SurfaceMesh surface = ExtractSurface(mesh);
  EXPECT_NEAR(SurfaceSignedVolume(mesh.nodes, surface), volume, 1e-12 * volume);
  // Static nodes on the bottom (z = 0), manipulated on the gripped end face.
  const double length = mesh.nodes.row(0).maxCoeff();
  for (const int i : mesh.node_groups.at(kStaticGroup)) EXPECT_NEAR(mesh.nodes(2, i), 0.0, 1e-12);
  for (const int i : mesh.node_groups.at(kManipulatedGroup)) {
    EXPECT_NEAR(mesh.nodes(0, i), length, 1e-12);
  }
  for (const int i : mesh.node_groups.at(kFeatureGroup)) {
    EXPECT_LT(mesh.nodes(0, i), 0.6 * length);  // far from the gripper
    EXPECT_TRUE(std::binary_search(surface.surface_nodes.begin(), surface.surface_nodes.end(), i));
  }
  ::testing::Test::RecordProperty(object.name + "_nodes", mesh.num_nodes());
  ::testing::Test::RecordProperty(object.name + "_tets", mesh.num_tets());
  std::printf("%s: %d nodes, %d tets\n", object.name.c_str(), mesh.num_nodes(), mesh.num_tets());
}

TEST(LoadGmsh, LoadsTheFoamBlock) {
  CheckReferenceObject({"foam_block", 378, 0.10 * 0.06 * 0.04, 1e-12});
}

TEST(LoadGmsh, LoadsTheFoamArch) {
  const double pi = std::acos(-1.0);
  // Box minus a half cylinder; the polygonal tunnel is slightly smaller.
  CheckReferenceObject(
      {"foam_arch", 450, 0.12 * 0.05 * 0.06 - 0.5 * pi * 0.03 * 0.03 * 0.05, 0.02});
}

TEST(LoadGmsh, ReadsFormats22And41AsciiAndBinaryIdentically) {
  const test::TempDir dir;
  const std::string source = kObjects + "foam_arch.msh";
  const TetMesh reference = LoadGmsh(source);
  for (const double version : {2.2, 4.1}) {
    for (const bool binary : {false, true}) {
      SCOPED_TRACE("version " + std::to_string(version) + (binary ? " binary" : " ascii"));
      const std::string path =
          dir.File("v" + std::to_string(version) + (binary ? "_bin" : "_ascii") + ".msh");
      ConvertGmshFile(source, path, version, binary);
      const TetMesh mesh = LoadGmsh(path);
      EXPECT_EQ(mesh.nodes, reference.nodes);
      EXPECT_EQ(mesh.tets, reference.tets);
      EXPECT_EQ(mesh.node_groups, reference.node_groups);
    }
  }
}

TEST(LoadGmsh, IsSafeToCallFromSeveralThreads) {
  const std::string path = kObjects + "foam_block.msh";
  const TetMesh reference = LoadGmsh(path);
  std::vector<TetMesh> meshes(4);
  std::vector<std::thread> threads;
  for (TetMesh& mesh : meshes) {
    threads.emplace_back([&mesh, &path] { mesh = LoadGmsh(path); });
  }
  for (std::thread& thread : threads) thread.join();
  for (const TetMesh& mesh : meshes) {
    EXPECT_EQ(mesh.nodes, reference.nodes);
    EXPECT_EQ(mesh.tets, reference.tets);
  }
}

TEST(LoadGmsh, LeavesTheProcessLocaleAlone) {
  const std::string before = std::setlocale(LC_ALL, nullptr);
  LoadGmsh(kObjects + "foam_block.msh");
  EXPECT_EQ(std::setlocale(LC_ALL, nullptr), before);
}

TEST(LoadGmsh, ScalesFileUnits) {
  const std::string path = kObjects + "foam_block.msh";
  const TetMesh metres = LoadGmsh(path);
  MeshLoadOptions mm;
  mm.length_unit_m = 1e-3;
  const TetMesh scaled = LoadGmsh(path, mm);
  EXPECT_TRUE(scaled.nodes.isApprox(1e-3 * metres.nodes, 1e-15));
  mm.length_unit_m = 0.0;
  EXPECT_THROW(LoadGmsh(path, mm), std::invalid_argument);
}

// ---- Broken files (MSH 2.2 ASCII written here). -------------------------

struct Element {
  int tag;
  int type;      // MSH type: 2 triangle, 4 tet, 5 hexahedron, 11 10-node tet, 15 point
  int physical;  // physical tag (0: none)
  std::vector<int> nodes;
};

// Nodes of two unit-corner tets sharing the face (1, 2, 3): 1 origin, 2 x,
// 3 y, 4 z, 5 (0.3, 0.3, -1).
const char* kFiveNodes = "1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0.3 0.3 -1\n";

std::string Msh22(const std::string& nodes, int num_nodes, const std::vector<Element>& elements,
                  const std::string& physical_names = "") {
  std::ostringstream out;
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  if (!physical_names.empty()) out << "$PhysicalNames\n" << physical_names << "$EndPhysicalNames\n";
  out << "$Nodes\n"
      << num_nodes << "\n"
      << nodes << "$EndNodes\n$Elements\n"
      << elements.size() << "\n";
  for (const Element& e : elements) {
    // Elementary entity = physical group, so that groups do not share entities.
    out << e.tag << " " << e.type << " 2 " << e.physical << " " << std::max(e.physical, 1);
    for (const int n : e.nodes) out << " " << n;
    out << "\n";
  }
  out << "$EndElements\n";
  return out.str();
}

// Expects LoadGmsh(path) to throw E with a message containing each part.
template <typename E>
void ExpectLoadError(const std::string& path, const std::vector<std::string>& parts,
                     const MeshLoadOptions& options = {}) {
  try {
    LoadGmsh(path, options);
    ADD_FAILURE() << "LoadGmsh accepted " << path;
  } catch (const E& e) {
    std::printf("message: %s\n", e.what());
    for (const std::string& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << part << "' not in: " << e.what();
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

TEST(LoadGmsh, AcceptsAValidSmallFileAndReordersInvertedTets) {
  const test::TempDir dir;
  // Tet 8 is inverted in the file.
  const std::string path =
      dir.Write("ok.msh", Msh22(kFiveNodes, 5, {{7, 4, 1, {1, 2, 3, 4}}, {8, 4, 1, {1, 2, 3, 5}}},
                                "1\n3 1 \"object\"\n"));
  const TetMesh mesh = LoadGmsh(path);
  ASSERT_EQ(mesh.num_tets(), 2);
  EXPECT_GT(TetSignedVolume(mesh.nodes, mesh, 1), 0.0);
  EXPECT_EQ(mesh.node_groups.at("object").size(), 5u);
}

TEST(LoadGmsh, RejectsAMissingFile) {
  ExpectLoadError<MeshFileError>("/nonexistent/dir/none.msh",
                                 {"/nonexistent/dir/none.msh", "cannot open"});
}

TEST(LoadGmsh, RejectsAReferenceToAMissingNode) {
  const test::TempDir dir;
  const std::string path = dir.Write(
      "missing.msh", Msh22(kFiveNodes, 5, {{1, 4, 1, {1, 2, 3, 4}}, {2, 4, 1, {1, 3, 2, 9}}}));
  ExpectLoadError<MeshFileError>(path, {path, "9"});
}

// MSH 4.1 ASCII: six nodes in one volume entity, tets 1 and 2 (nodes
// `tet2` for the second one); node 6 is in no tet.
std::string Msh41WithUnusedNode(const std::string& tet2) {
  return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
         "$Nodes\n1 6 1 6\n3 1 0 6\n1\n2\n3\n4\n5\n6\n"
         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.3 0.3 -1\n5 5 5\n$EndNodes\n"
         "$Elements\n1 2 1 2\n3 1 4 2\n1 1 2 3 4\n2 " +
         tet2 + "\n$EndElements\n";
}

TEST(LoadGmsh, RejectsAReferenceToAMissingNodeInMsh41) {
  const test::TempDir dir;
  const std::string path = dir.Write("missing41.msh", Msh41WithUnusedNode("1 3 2 9"));
  ExpectLoadError<MeshFileError>(path, {path, "node 9", "element 2"});
}

TEST(LoadGmsh, RejectsANodeInNoTet) {
  // (Gmsh's MSH 2.2 reader drops such nodes itself; in 4.1 they stay.)
  const test::TempDir dir;
  const std::string path = dir.Write("unused41.msh", Msh41WithUnusedNode("1 3 2 5"));
  ExpectLoadError<MeshValidationError>(path, {path, "node 6", "not used"});
}

TEST(LoadGmsh, RejectsADuplicateNodeInATet) {
  const test::TempDir dir;
  const std::string path = dir.Write(
      "dup.msh", Msh22(kFiveNodes, 5, {{1, 4, 1, {1, 2, 3, 4}}, {2, 4, 1, {1, 3, 5, 5}}}));
  ExpectLoadError<MeshValidationError>(path, {path, "element 2", "node 5", "twice"});
}

TEST(LoadGmsh, RejectsADegenerateTet) {
  const test::TempDir dir;
  const std::string path =
      dir.Write("flat.msh", Msh22("1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0.3 0.3 1e-12\n", 5,
                                  {{1, 4, 1, {1, 2, 3, 4}}, {2, 4, 1, {1, 3, 2, 5}}}));
  ExpectLoadError<MeshValidationError>(path, {path, "element 2", "degenerate"});
}

TEST(LoadGmsh, RejectsTetsTouchingAlongAnEdge) {
  const test::TempDir dir;
  const std::string path =
      dir.Write("edge.msh", Msh22("1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0 -1 0\n6 0 0 -1\n", 6,
                                  {{1, 4, 1, {1, 2, 3, 4}}, {2, 4, 1, {1, 2, 5, 6}}}));
  ExpectLoadError<MeshValidationError>(path, {path, "edge (nodes 1, 2)", "non-manifold"});
}

TEST(LoadGmsh, RejectsANodeBothStaticAndManipulated) {
  const test::TempDir dir;
  const std::string path =
      dir.Write("overlap.msh", Msh22(kFiveNodes, 5,
                                     {{1, 4, 1, {1, 2, 3, 4}},
                                      {2, 4, 1, {1, 3, 2, 5}},
                                      {3, 2, 2, {1, 2, 4}},
                                      {4, 2, 3, {2, 3, 4}}},
                                     "3\n3 1 \"object\"\n2 2 \"static\"\n2 3 \"manipulated\"\n"));
  ExpectLoadError<MeshValidationError>(path, {path, "node 2", "'static'", "'manipulated'"});
}

TEST(LoadGmsh, RejectsOtherVolumeElements) {
  const test::TempDir dir;
  const std::string tet10 = dir.Write(
      "tet10.msh", Msh22("1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0.5 0 0\n6 0.5 0.5 0\n7 0 0.5 0\n"
                         "8 0 0 0.5\n9 0 0.5 0.5\n10 0.5 0 0.5\n",
                         10, {{3, 11, 1, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}}}));
  ExpectLoadError<MeshFileError>(tet10, {tet10, "element 3", "MSH type 11", "order 2"});
  const std::string hex = dir.Write(
      "hex.msh", Msh22("1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n",
                       8, {{1, 4, 1, {1, 2, 4, 5}}, {5, 5, 1, {1, 2, 3, 4, 5, 6, 7, 8}}}));
  ExpectLoadError<MeshFileError>(hex, {hex, "element 5", "MSH type 5"});
}

TEST(LoadGmsh, RejectsAFileWithoutTets) {
  const test::TempDir dir;
  const std::string path = dir.Write("tri.msh", Msh22(kFiveNodes, 5, {{1, 2, 1, {1, 2, 3}}}));
  ExpectLoadError<MeshFileError>(path, {path, "no tetrahedra"});
}

TEST(LoadGmsh, RejectsAMissingRequiredGroup) {
  const test::TempDir dir;
  const std::string path = dir.Write(
      "nogroup.msh", Msh22(kFiveNodes, 5, {{1, 4, 1, {1, 2, 3, 4}}, {2, 4, 1, {1, 3, 2, 5}}}));
  MeshLoadOptions options;
  options.required_groups = {kManipulatedGroup};
  ExpectLoadError<MeshValidationError>(path, {path, "'manipulated'", "missing"}, options);
}

}  // namespace
}  // namespace femservo::fem

namespace femservo::fem {
namespace {

// A file on which Debian 12's libgmsh 4.8.4 segfaults inside gmsh::open
// (found by fuzz/gmsh_fuzzer): a clear MeshFileError, and this process lives.
TEST(GmshLoader, AFileThatCrashesLibgmshIsAnErrorNotACrash) {
  const std::string path = std::string(FEMSERVO_SOURCE_DIR) + "/fuzz/findings/libgmsh-4.8-segv-in-open.msh";
  try {
    LoadGmsh(path);
    FAIL() << "loaded a malformed file";
  } catch (const MeshFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace femservo::fem

// The viewer's pure parts: surface extraction, decimation, base64, poses,
// message checks (a malformed message is rejected with a reason), and the
// static files it will and will not serve.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "procs/viewer/foxglove_messages.h"
#include "procs/viewer/scene_geometry.h"
#include "procs/viewer/static_files.h"
#include "procs/viewer/viewer_inputs.h"

namespace femservo::viewer {
namespace {

TEST(SurfaceTriangles, OneTetrahedronHasFourOutwardFaces) {
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const std::vector<int32_t> tri = SurfaceTriangles({0, 1, 2, 3}, xyz);
  ASSERT_EQ(tri.size(), 12u);
  for (size_t t = 0; t < tri.size(); t += 3) {
    auto P = [&](int32_t i, int k) { return xyz[3 * i + k]; };
    double e1[3], e2[3], c[3];
    for (int k = 0; k < 3; ++k) {
      e1[k] = P(tri[t + 1], k) - P(tri[t], k);
      e2[k] = P(tri[t + 2], k) - P(tri[t], k);
      c[k] = (P(tri[t], k) + P(tri[t + 1], k) + P(tri[t + 2], k)) / 3 - 0.25;  // from the centroid
    }
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    EXPECT_GT(n[0] * c[0] + n[1] * c[1] + n[2] * c[2], 0) << "face " << t / 3 << " points inward";
  }
}

TEST(SurfaceTriangles, SharedFacesAreInside) {
  // Two tetrahedra sharing face (1, 2, 3): 6 boundary faces, not 8.
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  EXPECT_EQ(SurfaceTriangles({0, 1, 2, 3, 4, 1, 2, 3}, xyz).size(), 18u);
  EXPECT_THROW(SurfaceTriangles({0, 1, 2, 9}, xyz), std::invalid_argument);
}

TEST(Decimation, KeepsEveryKthPoint) {
  EXPECT_EQ(DecimationStride(4000, 5000), 1);
  EXPECT_EQ(DecimatedCount(4000, 5000), 4000);
  EXPECT_EQ(DecimationStride(12000, 5000), 3);
  EXPECT_EQ(DecimatedCount(12000, 5000), 4000);
  EXPECT_EQ(DecimatedCount(10001, 5000), 3334);
  EXPECT_EQ(DecimatedCount(0, 5000), 0);
}

TEST(Base64, MatchesRfc4648) {
  EXPECT_EQ(Base64("f", 1), "Zg==");
  EXPECT_EQ(Base64("fo", 2), "Zm8=");
  EXPECT_EQ(Base64("foobar", 6), "Zm9vYmFy");
}

TEST(Poses, QuaternionOfRowMajorRotation) {
  // 90 degrees about z, translation (1, 2, 3).
  const double X[16] = {0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1};
  const Pose p = PoseFromRowMajor(X);
  EXPECT_NEAR(p.q[2], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(p.q[3], std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(p.p[1], 2);
  const std::array<double, 16> I = ComposeWithInverse(X, X);
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(I[i], (i % 5 == 0) ? 1 : 0, 1e-12);
  const std::array<double, 4> q = QuaternionFromXTo({0, 2, 0});  // +x onto +y: 90 degrees about z
  EXPECT_NEAR(q[2], std::sqrt(0.5), 1e-12);
}

std::vector<uint8_t> Encode(const fem_state_t& m) {
  std::vector<uint8_t> b(static_cast<size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

fem_state_t Tet() {
  fem_state_t m;
  m.header.frame = "C";
  m.n_nodes = 4;
  m.n3 = 12;
  m.x = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.v.assign(12, 0.f);
  m.n_tets = 1;
  m.n4 = 4;
  m.tets = {0, 1, 2, 3};
  return m;
}

TEST(ViewerInputs, KeepsAValidFemStateWithItsSurface) {
  ViewerInputs in;
  const std::vector<uint8_t> b = Encode(Tet());
  EXPECT_EQ(in.Ingest("FEM_STATE", b.data(), b.size()), "");
  const InputSnapshot s = in.Take();
  ASSERT_TRUE(s.fem.changed);
  EXPECT_EQ(s.surface->size(), 12u);
  EXPECT_FALSE(in.Take().fem.changed);
}

TEST(ViewerInputs, RejectsMalformedMessagesWithAReason) {
  ViewerInputs in;
  std::vector<uint8_t> b = Encode(Tet());
  EXPECT_NE(in.Ingest("FEM_STATE", b.data(), b.size() - 3), "");  // truncated
  std::vector<uint8_t> wrong = b;
  wrong[0] ^= 0xff;  // fingerprint
  EXPECT_NE(in.Ingest("FEM_STATE", wrong.data(), wrong.size()), "");
  fem_state_t bad = Tet();
  bad.tets = {0, 1, 2, 7};  // a node that does not exist
  b = Encode(bad);
  EXPECT_NE(in.Ingest("FEM_STATE", b.data(), b.size()).find("outside"), std::string::npos);
  fem_state_t nan = Tet();
  nan.x[4] = std::nanf("");
  b = Encode(nan);
  EXPECT_NE(in.Ingest("FEM_STATE", b.data(), b.size()), "");
  EXPECT_FALSE(in.Take().fem.msg);
}

TEST(StaticFiles, ServesThePageAndPackagesButNothingElse) {
  const std::string root = std::string(FEMSERVO_SOURCE_DIR) + "/procs/viewer/web";
  const std::string modules = std::string(FEMSERVO_SOURCE_DIR) + "/third_party/npm/node_modules";
  std::ifstream probe(modules + "/three/package.json");
  if (!probe) GTEST_SKIP() << "npm packages not installed (scripts/install-deps)";
  const StaticFiles files(root, modules);
  HttpFile f;
  EXPECT_TRUE(files.Get("/", &f));
  EXPECT_NE(f.body.find("<html"), std::string::npos);
  EXPECT_TRUE(files.Get("/vendor/@foxglove/ws-protocol/dist/esm/src/parse", &f));  // the ".js" its imports omit
  EXPECT_EQ(f.content_type, "text/javascript; charset=utf-8");
  EXPECT_FALSE(files.Get("/../README.md", &f));
  EXPECT_FALSE(files.Get("/vendor/three/../../../../etc/passwd", &f));
  EXPECT_FALSE(files.Get("/vendor/debug/package.json", &f));  // not a package the page loads
  EXPECT_THROW(StaticFiles(root, "/nonexistent"), std::runtime_error);
}

TEST(JsonSchema, EveryAdvertisedSchemaParses) {
  for (const char* name : {"foxglove.PointCloud", "foxglove.SceneUpdate", "foxglove.FrameTransform",
                           "femservo.MeshTopology", "femservo.ServoStatus", "femservo.PlaybackState"}) {
    EXPECT_EQ(json::parse(JsonSchema(name))["type"], "object") << name;
  }
  EXPECT_THROW(JsonSchema("foxglove.Nothing"), std::out_of_range);
}

}  // namespace
}  // namespace femservo::viewer

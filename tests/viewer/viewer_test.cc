// femservo_viewer as a process: its page in headless Chromium (a recorded
// session), the Foxglove protocol with the npm client (live LCM), and its
// bounds (connect/disconnect cycles, a client that never reads).
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "femservo/heartbeat_t.hpp"
#include "femservo/sim_object_truth_t.hpp"
#include "procs/viewer/scene_geometry.h"
#include "tests/harness/process_harness.h"
#include "tests/viewer/viewer_test_util.h"

namespace femservo::testing {
namespace {

using nlohmann::json;

int ExpectedSurfaceTriangles() {
  const fem_state_t m = SyntheticSession{}.FemState(0, 0, true);
  return static_cast<int>(viewer::SurfaceTriangles(m.tets, m.x).size() / 3);
}

std::vector<std::string> ViewerArgv(const std::string& url, int port) {
  return {BinaryPath("femservo_viewer"), "--lcm-url", url, "--port", std::to_string(port)};
}

TEST(ViewerPage, ShowsARecordedSessionInHeadlessChromium) {
  TempDir dir;
  SyntheticSession session;
  session.cloud_points = 6000;                         // decimated to 3000 (every 2nd point)
  session.WriteLog(dir.File("session.lcmlog"), 40.0);  // still playing when a slow host has the page up
  const int port = FreeTcpPort();
  std::vector<std::string> argv = ViewerArgv(UniqueLcmUrl(), port);
  argv.insert(argv.end(), {"--log", dir.File("session.lcmlog")});
  TestProcess viewer(argv);
  const std::string shot = dir.File("viewer.png");
  const json r = RunNodeScript("browser_check.js", "http://127.0.0.1:" + std::to_string(port) + "/ 5 " + shot + " 90");
  ASSERT_FALSE(r.contains("error")) << r.dump() << "\n" << viewer.output();
  const json& s = r["state"];
  EXPECT_TRUE(s["connected"].get<bool>());
  EXPECT_EQ(s["mesh"]["vertices"], SyntheticSession::kNodes);
  EXPECT_EQ(s["mesh"]["triangles"], ExpectedSurfaceTriangles());
  EXPECT_GE(s["mesh"]["updates"].get<int>(), 5);
  EXPECT_EQ(s["cloud"]["points"], viewer::DecimatedCount(6000, 5000));
  EXPECT_EQ(s["features"]["measured"], 2);
  EXPECT_EQ(s["features"]["model"], 2);
  EXPECT_EQ(s["features"]["targets"], 2);
  EXPECT_EQ(s["features"]["errors"], 2);
  EXPECT_EQ(s["frames"]["gripper_axes"], 3);
  EXPECT_EQ(s["frames"]["camera_lines"], 1);
  EXPECT_EQ(s["status"]["state"], "running");
  EXPECT_TRUE(s["playback"].is_object()) << "no timeline for a log";
  // The render: more than 2 % of the 3D view is not background, in many colours
  // (the mesh is coloured by displacement; features, cloud, frustum).
  const json& px = r["pixels"];
  EXPECT_GT(px["non_background"].get<double>(), 0.02 * px["scene_pixels"].get<double>()) << px.dump();
  EXPECT_GE(px["colours"].get<int>(), 20) << px.dump();
  if (const char* keep = std::getenv("FEMSERVO_VIEWER_SCREENSHOT"))
    std::filesystem::copy_file(shot, keep, std::filesystem::copy_options::overwrite_existing);
}

TEST(ViewerProtocol, TheNpmFoxgloveClientDecodesEveryChannel) {
  const std::string url = UniqueLcmUrl();
  const int port = FreeTcpPort();
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  auto rx = test.node.StartReceiving();
  TestProcess viewer(ViewerArgv(url, port));
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "viewer", 20)) << viewer.output();
  SyntheticSession session;
  session.cloud_points = 5000;
  // The true object of a simulation: the synthetic mesh's surface.
  const fem_state_t mesh = session.FemState(0, 0, true);
  sim_object_truth_t truth{};
  truth.header.frame = "C";
  truth.vertices = mesh.x;
  truth.n_vertices = mesh.n_nodes;
  truth.n3 = mesh.n3;
  truth.triangles = viewer::SurfaceTriangles(mesh.tets, mesh.x);
  truth.n_tri3 = static_cast<int32_t>(truth.triangles.size());
  truth.n_triangles = truth.n_tri3 / 3;
  SessionPublisher publisher(test.node, session);
  for (int i = 0; i < 10; ++i) test.node.Publish("SIM_OBJECT_TRUTH", truth);
  // A malformed FEM_STATE: dropped and counted, nothing else.
  const std::string good = EncodeMessage(session.FemState(1, 1, false));
  test.node.PublishRaw("FEM_STATE", good.data(), good.size() - 7);
  const json r = RunNodeScript("foxglove_client_check.js", "ws://127.0.0.1:" + std::to_string(port) + "/ 4");
  ASSERT_TRUE(r["errors"].empty()) << r.dump();
  EXPECT_EQ(r["serverInfo"]["supportedEncodings"], json::array({"json"}));
  for (const char* topic :
       {"/femservo/mesh/topology", "/femservo/mesh/nodes", "/femservo/mesh", "/femservo/cloud", "/femservo/features",
        "/femservo/frames", "/femservo/tf/X_BC", "/femservo/tf/X_CG", "/femservo/status"}) {
    ASSERT_TRUE(r["channels"].contains(topic)) << topic << " not advertised: " << r.dump();
    const json& c = r["channels"][topic];
    EXPECT_GT(c["messages"].get<int>(), 0) << topic;
    EXPECT_EQ(c["invalid"], 0) << topic << ": " << c["first_error"];
  }
  EXPECT_EQ(r["channels"]["/femservo/cloud"]["points"], 5000);
  EXPECT_EQ(r["channels"]["/femservo/mesh/nodes"]["points"], SyntheticSession::kNodes);
  for (const char* schema : {"foxglove.PointCloud", "foxglove.SceneUpdate", "foxglove.FrameTransform",
                             "femservo.MeshTopology", "femservo.ServoStatus"}) {
    bool seen = false;
    for (const auto& kv : r["channels"].items())
      seen |= kv.value()["schemaName"] == schema && kv.value()["messages"] > 0;
    EXPECT_TRUE(seen) << "no message decoded of " << schema;
  }
  // The truth ghost was published 10 times before the client came: it gets none
  // until the next; the rejected FEM_STATE is in HEARTBEAT.
  EXPECT_TRUE(WaitForHeartbeat(heartbeats, "viewer", 5, [](const heartbeat_t& h) { return h.rejected >= 1; }));
}

TEST(ViewerRobustness, ConnectCyclesAndAStalledClientLeaveTheOthersAt20Hz) {
  const std::string url = UniqueLcmUrl();
  const int port = FreeTcpPort();
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  auto rx = test.node.StartReceiving();
  TestProcess viewer(ViewerArgv(url, port));
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "viewer", 20)) << viewer.output();
  SyntheticSession session;
  session.cloud_points = 5000;
  SessionPublisher publisher(test.node, session);
  {
    const json warm = RunNodeScript("foxglove_client_check.js", "ws://127.0.0.1:" + std::to_string(port) + "/ 2");
    ASSERT_TRUE(warm["errors"].empty()) << warm.dump();
  }
  const long rss_before = RssKb(viewer.pid());
  for (int i = 0; i < 100; ++i) {
    RawWsClient c(port);
    c.SendText(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":4}]})");
  }
  // Subscribes to every channel, then never reads.
  RawWsClient stalled(port);
  std::string subs;
  for (int ch = 1; ch <= 10; ++ch)
    subs += std::string(subs.empty() ? "" : ",") + "{\"id\":" + std::to_string(ch) +
            ",\"channelId\":" + std::to_string(ch) + "}";
  stalled.SendText("{\"op\":\"subscribe\",\"subscriptions\":[" + subs + "]}");
  stalled.SendText("not json at all");  // counted, answered, not fatal
  const json r = RunNodeScript("foxglove_client_check.js", "ws://127.0.0.1:" + std::to_string(port) + "/ 6");
  ASSERT_TRUE(r["errors"].empty()) << r.dump();
  const double cloud_hz = r["channels"]["/femservo/cloud"]["rate_hz"],
               mesh_hz = r["channels"]["/femservo/mesh/nodes"]["rate_hz"];
  std::printf(
      "BENCH viewer_update_hz %.1f Hz (450-node mesh and 5000-point cloud, %.1f Hz cloud; beside a stalled client)\n",
      std::min(cloud_hz, mesh_hz), cloud_hz);
  EXPECT_GE(cloud_hz, 20.0);
  EXPECT_GE(mesh_hz, 20.0);
  const long rss_after = RssKb(viewer.pid());
  std::printf("viewer RSS %ld kB before the cycles, %ld kB after them and 6 s with a stalled client\n", rss_before,
              rss_after);
  EXPECT_LT(rss_after - rss_before, 64 * 1024) << "kB";
  // The stalled client's queue overflowed and dropped its oldest frames.
  const auto hb = WaitForHeartbeat(heartbeats, "viewer", 5, [](const heartbeat_t& h) { return h.dropped > 0; });
  ASSERT_TRUE(hb) << viewer.output();
  EXPECT_NE(hb->detail.find("bad client messages"), std::string::npos);
  EXPECT_EQ(viewer.running(), true);
}

}  // namespace
}  // namespace femservo::testing

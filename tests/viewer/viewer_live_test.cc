// The viewer against the running simulated system (deploy/sim-one-host.yaml,
// a task started): in headless Chromium, the page's mesh has as many vertices
// as FEM_STATE has nodes, its cloud the decimated size of OBJECT_CLOUD, the
// measured and model features and the task's targets are shown, and the
// render is not empty.
#include <algorithm>

#include <gtest/gtest.h>

#include "femservo/fem_state_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "procs/viewer/scene_geometry.h"
#include "tests/harness/process_harness.h"
#include "tests/viewer/viewer_test_util.h"

namespace femservo::testing {
namespace {

using nlohmann::json;

bool Running(const heartbeat_t& h) { return h.state == heartbeat_t::STATE_RUNNING; }

TEST(ViewerPage, ShowsTheRunningSimulatedSystemInHeadlessChromium) {
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  Collector<fem_state_t> fem_states(test.node, "FEM_STATE");
  Collector<point_cloud_t> clouds(test.node, "OBJECT_CLOUD");
  test.node.Start();
  TempDir logs;
  TestProcess launch({BinaryPath("femservo"), "launch", std::string(FEMSERVO_SOURCE_DIR) + "/deploy/sim-one-host.yaml",
                      "--quiet", "--lcm-url", url, "--log-dir", logs.path()});
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "controller", 120.0, Running)) << launch.output();
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "fem_server", 60.0, Running)) << launch.output();
  TestProcess task({BinaryPath("femservo"), "task", "--lcm-url", url, "--features", "1,2", "--target",
                    "0,-0.01,0,0,-0.01,0", "--relative", "--hold", "0.3", "--wait", "120"});
  const int port = FreeTcpPort();
  TestProcess viewer({BinaryPath("femservo_viewer"), "--lcm-url", url, "--port", std::to_string(port)});
  TempDir dir;
  const json r = RunNodeScript("browser_check.js",
                               "http://127.0.0.1:" + std::to_string(port) + "/ 10 " + dir.File("live.png") + " 120");
  ASSERT_FALSE(r.contains("error")) << r.dump() << "\n" << viewer.output() << launch.output();
  const json& s = r["state"];

  const std::vector<fem_state_t> states = fem_states.messages();
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(s["mesh"]["vertices"], states.back().n_nodes);
  // Frame by frame the segmented cloud's size changes a little: the page's
  // count is the decimated size of one of the clouds sent meanwhile.
  const std::vector<point_cloud_t> sent = clouds.messages();
  ASSERT_FALSE(sent.empty());
  int lo = sent.front().n, hi = sent.front().n;
  for (const point_cloud_t& c : sent) {
    lo = std::min(lo, c.n);
    hi = std::max(hi, c.n);
  }
  const int shown = s["cloud"]["points"].get<int>();
  EXPECT_GE(shown, viewer::DecimatedCount(lo, 5000)) << s.dump();
  EXPECT_LE(shown, viewer::DecimatedCount(hi, 5000)) << s.dump();
  EXPECT_GT(shown, 100) << s.dump();
  // Markers 1 and 2 face the camera; the object's third feature (3, on the
  // far end face) is in the model but never measured.
  EXPECT_GE(s["features"]["measured"].get<int>(), 2) << s.dump();
  EXPECT_EQ(s["features"]["model"], 3) << s.dump();
  EXPECT_EQ(s["features"]["targets"], 2) << s.dump();
  const json& px = r["pixels"];
  EXPECT_GT(px["non_background"].get<double>(), 0.02 * px["scene_pixels"].get<double>()) << px.dump();
  EXPECT_GE(px["colours"].get<int>(), 20) << px.dump();
  EXPECT_EQ(task.Wait(120.0), 0) << task.output();
  EXPECT_EQ(launch.Stop(), 0) << launch.output();
}

}  // namespace
}  // namespace femservo::testing

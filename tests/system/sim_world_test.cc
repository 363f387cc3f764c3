// sim_world with the shipped configs: it follows the simulated robot, publishes
// the truth in the camera frame, and stops cleanly on SIGTERM although it links
// OpenBLAS (whose threads start before main with the signals unblocked).
#include <cmath>
#include <csignal>

#include <gtest/gtest.h>

#include "femservo/sim_object_truth_t.hpp"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

TEST(SimWorld, PublishesTheTruthAndStopsCleanly) {
  const std::string root = FEMSERVO_SOURCE_DIR;
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  Collector<sim_object_truth_t> truth(test.node, "SIM_OBJECT_TRUTH");
  test.node.Start();
  TestProcess bridge({BinaryPath("femservo_robot_bridge"), "--config", root + "/config/robot_bridge.yaml", "--lcm-url", url});
  TestProcess world({BinaryPath("femservo_sim_world"), "--config", root + "/config/sim_world.yaml", "--lcm-url", url});
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "sim_world", 30.0, [](const heartbeat_t& h) {
    return h.state == heartbeat_t::STATE_RUNNING;
  })) << world.output();
  ASSERT_TRUE(truth.WaitForCount(10, 20.0)) << world.output();
  const sim_object_truth_t t = truth.messages().back();
  EXPECT_EQ(t.header.frame, "C");
  EXPECT_EQ(t.n_markers, 3);
  EXPECT_EQ(t.n3, 3 * t.n_vertices);
  EXPECT_GT(t.n_triangles, 500);
  for (int i = 0; i < t.n_markers; ++i) {
    // In front of the camera of config/robot_bridge.yaml, about half a metre away.
    EXPECT_GT(t.markers_C[3 * i + 2], 0.3);
    EXPECT_LT(t.markers_C[3 * i + 2], 0.9);
  }
  world.Signal(SIGTERM);
  EXPECT_EQ(world.Wait(10.0), 0) << world.output();
  EXPECT_EQ(bridge.Stop(), 0) << bridge.output();
}

}  // namespace
}  // namespace femservo::testing

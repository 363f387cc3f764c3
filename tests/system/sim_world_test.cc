// sim_world with the shipped configs: it follows the simulated robot, publishes
// the truth in the camera frame, and stops cleanly on SIGTERM although it links
// OpenBLAS (whose threads start before main with the signals unblocked).
#include <cmath>
#include <chrono>
#include <csignal>
#include <thread>

#include <Eigen/Core>

#include <gtest/gtest.h>

#include "femservo/sim_object_truth_t.hpp"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

// The simulated robot and sim_world with the shipped configs on a test URL.
struct WorldRig {
  const std::string root = FEMSERVO_SOURCE_DIR;
  const std::string url = UniqueLcmUrl();
  TestNode test{url};
  Collector<heartbeat_t> heartbeats{test.node, "HEARTBEAT"};
  Collector<sim_object_truth_t> truth{test.node, "SIM_OBJECT_TRUTH"};
  TestProcess bridge{{BinaryPath("femservo_robot_bridge"), "--config", root + "/config/robot_bridge.yaml", "--lcm-url", url}};
  TestProcess world{{BinaryPath("femservo_sim_world"), "--config", root + "/config/sim_world.yaml", "--lcm-url", url}};

  WorldRig() { test.node.Start(); }
  bool Running() {
    return WaitForHeartbeat(heartbeats, "sim_world", 30.0,
                            [](const heartbeat_t& h) { return h.state == heartbeat_t::STATE_RUNNING; })
        .has_value();
  }
};

TEST(SimWorld, PublishesTheTruthAndStopsCleanly) {
  WorldRig rig;
  ASSERT_TRUE(rig.Running()) << rig.world.output();
  Collector<sim_object_truth_t>& truth = rig.truth;
  TestProcess& bridge = rig.bridge;
  TestProcess& world = rig.world;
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

Eigen::Vector3d Marker1(const sim_object_truth_t& t) {
  return Eigen::Vector3d(t.markers_C[0], t.markers_C[1], t.markers_C[2]);
}

// `femservo push` (SIM_PUSH): the true object moves along the push and swings
// back after it; a push above max_push_force is rejected, counted, and moves
// nothing.
TEST(SimWorld, APushByCommandMovesTheObjectAndAHostileOneIsRejected) {
  WorldRig rig;
  ASSERT_TRUE(rig.Running()) << rig.world.output();
  Collector<heartbeat_t>& heartbeats = rig.heartbeats;
  Collector<sim_object_truth_t>& truth = rig.truth;
  TestProcess& bridge = rig.bridge;
  TestProcess& world = rig.world;
  // At rest first: the block settles under gravity in the gripper.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const Eigen::Vector3d rest = Marker1(truth.messages().back());
  auto push = [&](const std::string& force, const std::string& duration) {
    TestProcess cmd({BinaryPath("femservo"), "push", "--lcm-url", rig.url, "--force", force, "--duration", duration});
    EXPECT_EQ(cmd.Wait(20.0), 0) << cmd.output();
  };

  // Hostile: 100 N (the block weighs 0.1 N; max_push_force is 5 N).
  const size_t before_hostile = truth.messages().size();
  push("100,0,0", "0.5");
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  double moved = 0.0;
  const std::vector<sim_object_truth_t> after_hostile = truth.messages();
  for (size_t k = before_hostile; k < after_hostile.size(); ++k) {
    moved = std::max(moved, (Marker1(after_hostile[k]) - rest).norm());
  }
  EXPECT_LT(moved, 0.001) << "a rejected push moved the object";
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "sim_world", 5.0, [](const heartbeat_t& h) { return h.rejected >= 1; }))
      << world.output();

  // 0.5 N along +z_C (away from the camera: across the block, which it
  // bends) for 0.5 s around feature 1.
  const size_t before = truth.messages().size();
  push("0,0,0.5", "0.5");
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  double along = 0.0;
  const std::vector<sim_object_truth_t> pushed = truth.messages();
  for (size_t k = before; k < pushed.size(); ++k) along = std::max(along, Marker1(pushed[k]).z() - rest.z());
  std::printf("FIGURE 0.5 N push for 0.5 s: feature 1 moved %.1f mm along it\n", 1e3 * along);
  EXPECT_GT(along, 0.002);
  // It swings back once the push ends.
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const double back = (Marker1(truth.messages().back()) - rest).norm();
  std::printf("FIGURE 3 s after the push: %.2f mm from rest\n", 1e3 * back);
  EXPECT_LT(back, 0.003);
  EXPECT_EQ(bridge.Stop(), 0) << bridge.output();
  EXPECT_EQ(world.Stop(), 0) << world.output();
}

}  // namespace
}  // namespace femservo::testing

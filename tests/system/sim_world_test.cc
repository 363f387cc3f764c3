// sim_world with the shipped configs: it follows the simulated robot, publishes
// the truth in the camera frame, and stops cleanly on SIGTERM although it links
// OpenBLAS (whose threads start before main with the signals unblocked).
#include <algorithm>
#include <cmath>
#include <chrono>
#include <csignal>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include <Eigen/Core>

#include <gtest/gtest.h>

#include "femservo/sim_object_truth_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/harness/shipped_sim_world.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

// The simulated robot and sim_world on a test URL: the shipped configs, or
// `world_config`; with `time_factor` > 0 both on SIM_CLOCK from `femservo simclock`.
struct WorldRig {
  const std::string root = FEMSERVO_SOURCE_DIR;
  const std::string url = UniqueLcmUrl();
  TestNode test{url};
  Collector<heartbeat_t> heartbeats{test.node, "HEARTBEAT"};
  Collector<sim_object_truth_t> truth{test.node, "SIM_OBJECT_TRUTH"};
  std::unique_ptr<TestProcess> clock;
  std::unique_ptr<TestProcess> bridge_process;
  std::unique_ptr<TestProcess> world_process;
  TestProcess& bridge;
  TestProcess& world;

  explicit WorldRig(const std::string& world_config = "", double time_factor = 0.0)
      : clock(time_factor > 0.0 ? std::make_unique<TestProcess>(std::vector<std::string>{
                                      BinaryPath("femservo"), "simclock", "--lcm-url", url, "--time-factor",
                                      std::to_string(time_factor)})
                                : nullptr),
        bridge_process(Start("femservo_robot_bridge", root + "/config/robot_bridge.yaml", time_factor > 0.0)),
        world_process(Start("femservo_sim_world", world_config.empty() ? root + "/config/sim_world.yaml" : world_config,
                            time_factor > 0.0)),
        bridge(*bridge_process),
        world(*world_process) {
    test.node.Start();
  }
  std::unique_ptr<TestProcess> Start(const std::string& binary, const std::string& config, bool sim_clock) {
    std::vector<std::string> argv{BinaryPath(binary), "--config", config, "--lcm-url", url};
    if (sim_clock) argv.push_back("--sim-clock");
    return std::make_unique<TestProcess>(argv);
  }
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

// A sim_world config from the shipped one with `replace` done (key line -> line).
std::string WorldConfig(const TempDir& dir, const std::vector<std::pair<std::string, std::string>>& replace) {
  std::ifstream in(std::string(FEMSERVO_SOURCE_DIR) + "/config/sim_world.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  for (const auto& [from, to] : replace) {
    const size_t at = s.find(from);
    if (at == std::string::npos) throw std::runtime_error("config/sim_world.yaml has no '" + from + "'");
    s.replace(at, from.size(), to);
  }
  const std::string path = dir.File("sim_world.yaml");
  std::ofstream(path) << s;
  return path;
}

// Issue 6: a sim_world that cannot keep up with the wall clock (a 0.5 ms
// physics step on the fine mesh: 2,000 steps per second) says so in its
// HEARTBEAT, degraded, with the figures and the fix.
TEST(SimWorld, SaysWhenItCannotKeepUp) {
  TempDir dir;
  const std::string root = FEMSERVO_SOURCE_DIR;
  WorldRig rig(WorldConfig(dir, {{"fem_server/objects/foam_block_fine.msh", root + "/fem_server/objects/foam_block_fine.msh"},
                                 {"physics_step: 0.01", "physics_step: 0.0005"}}));
  const std::optional<heartbeat_t> h = WaitForHeartbeat(rig.heartbeats, "sim_world", 40.0, [](const heartbeat_t& h) {
    return h.state == heartbeat_t::STATE_DEGRADED && h.detail.find("cannot keep up") != std::string::npos;
  });
  ASSERT_TRUE(h) << rig.world.output();
  std::printf("FIGURE sim_world with a 0.5 ms step: '%s'\n", h->detail.c_str());
  EXPECT_NE(h->detail.find("for a 0.5 ms physics step"), std::string::npos) << h->detail;
  EXPECT_NE(h->detail.find("femservo launch --time-factor"), std::string::npos) << h->detail;
  EXPECT_GT(h->overruns, 100);
  // And the log says it, rate limited.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::string log = rig.world.output();
  EXPECT_NE(log.find("cannot keep up"), std::string::npos) << log;
  EXPECT_EQ(rig.world.Stop(), 0) << rig.world.output();
  EXPECT_EQ(rig.bridge.Stop(), 0) << rig.bridge.output();
}

// On SIM_CLOCK at time factor 0.5 it follows the clock: it says so (log and
// HEARTBEAT), stamps its truth in simulated time at its rate in that time.
TEST(SimWorld, OnSimClockSaysWhichTimeFactorItFollows) {
  WorldRig rig("", 0.5);
  const std::optional<heartbeat_t> h = WaitForHeartbeat(rig.heartbeats, "sim_world", 40.0, [](const heartbeat_t& h) {
    return h.state == heartbeat_t::STATE_RUNNING && h.detail.find("(measured") != std::string::npos;
  });
  ASSERT_TRUE(h) << rig.world.output() << rig.clock->output();
  std::printf("FIGURE sim_world at time factor 0.5: '%s'\n", h->detail.c_str());
  EXPECT_NE(h->detail.find("follows SIM_CLOCK at time factor 0.50"), std::string::npos) << h->detail;
  EXPECT_NE(rig.world.output().find("follows SIM_CLOCK at time factor 0.50"), std::string::npos);

  rig.truth.Clear();
  const double wall0 = MonotonicSeconds();
  std::this_thread::sleep_for(std::chrono::seconds(4));
  const std::vector<sim_object_truth_t> t = rig.truth.messages();
  const double wall = MonotonicSeconds() - wall0;
  ASSERT_GT(t.size(), 10u);
  const double sim = 1e-6 * static_cast<double>(t.back().header.utime - t.front().header.utime);
  const double rate = static_cast<double>(t.size() - 1) / sim;
  std::printf("FIGURE truth %.1f Hz in simulated time over %.2f s simulated, %.2f s wall\n", rate, sim, wall);
  EXPECT_GT(rate, 0.6 * ShippedTruthRate());
  EXPECT_LT(rate, 1.05 * ShippedTruthRate());
  EXPECT_GT(sim / wall, 0.25);  // about 0.5 of wall time; a loaded host only slows it
  EXPECT_LT(sim / wall, 0.6);
  EXPECT_LT(t.back().header.utime, WallUtime() - 1'000'000) << "the truth is stamped in wall time";
  EXPECT_EQ(rig.world.Stop(), 0) << rig.world.output();
  EXPECT_EQ(rig.bridge.Stop(), 0) << rig.bridge.output();
  EXPECT_EQ(rig.clock->Stop(), 0) << rig.clock->output();
}

}  // namespace
}  // namespace femservo::testing

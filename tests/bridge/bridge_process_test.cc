// robot_bridge as a process: a fake controller arms it, streams commands and
// dies; bad commands never move the robot and are counted.
#include <atomic>
#include <fstream>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/bridge_cmd_t.hpp"
#include "femservo/gripper_cmd_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/harness/arm_bridge.h"
#include "tests/harness/test_key.h"
#include "tests/harness/fake_controller.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

// Datasheet joint velocity limits (rad/s): no ROBOT_STATE may ever exceed them.
constexpr double kDqMax[7] = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};

double Speed(const robot_state_t& s) { return std::sqrt(s.V_G_C[0] * s.V_G_C[0] + s.V_G_C[1] * s.V_G_C[1] + s.V_G_C[2] * s.V_G_C[2]); }

struct Rig {
  Rig() : url(UniqueLcmUrl()), test(url), states(test.node, "ROBOT_STATE"), heartbeats(test.node, "HEARTBEAT") {
    test.node.Start();
    std::ofstream cfg(dir.File("bridge.yaml"));
    cfg << "state_rate: 500\ncontroller: fake_controller\n"
        << "workspace: {min: [0.1, -0.6, 0.05], max: [0.9, 0.6, 0.9]}\n";
    cfg.close();
    bridge = std::make_unique<TestProcess>(std::vector<std::string>{
        BinaryPath("femservo_robot_bridge"), "--config", dir.File("bridge.yaml"), "--lcm-url", url});
  }
  int64_t Arm() { return ArmBridge(test.node, states, "fake_controller"); }
  TempDir dir;
  std::string url;
  TestNode test;
  Collector<robot_state_t> states;
  Collector<heartbeat_t> heartbeats;
  std::unique_ptr<TestProcess> bridge;
};

TEST(BridgeProcess, ControllerDiesAndTheRobotComesToRestWithinLimits) {
  Rig rig;
  ASSERT_TRUE(rig.states.WaitForCount(10, 20.0)) << rig.bridge->output();
  const int64_t session = rig.Arm();
  ASSERT_GT(session, 0) << rig.bridge->output();
  FakeController controller(rig.test.node, "fake_controller");
  controller.vx = 0.02;
  controller.session = session;
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().mode == robot_state_t::MODE_RUNNING && std::abs(Speed(all.back()) - 0.02) < 0.002;
  }, 20.0)) << rig.bridge->output();

  controller.Die();
  const double t_die = MonotonicSeconds();
  rig.states.Clear();
  // The stream stops: a hold (at rest, armed) within the command timeout...
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    if (all.empty()) return false;
    const robot_state_t& s = all.back();
    double dq = 0.0;
    for (double v : s.dq_cmd) dq = std::max(dq, std::abs(v));
    return dq == 0.0 && s.mode == robot_state_t::MODE_ARMED;
  }, 10.0)) << rig.bridge->output();
  const double t_rest = MonotonicSeconds() - t_die;
  const robot_state_t held = rig.states.messages().back();
  EXPECT_EQ(held.fault.rfind("command timeout: holding", 0), 0u) << held.fault;
  EXPECT_GE(held.command_holds, 1);
  // 50 ms timeout + the deceleration from 2 cm/s (a few ms); the rest is this
  // host's scheduling and LCM: a wide margin, the exact figure is printed.
  EXPECT_LT(t_rest, 1.0);
  std::printf("rest %.0f ms after the last command (timeout 50 ms)\n", 1e3 * t_rest);
  // ...and, the controller's HEARTBEAT gone too, a latched fault after heartbeat_timeout (2.5 s).
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().mode == robot_state_t::MODE_FAULT;
  }, 10.0)) << rig.bridge->output();
  EXPECT_EQ(rig.states.messages().back().fault, "controller heartbeat lost");
  EXPECT_NE(rig.bridge->output().find("FAULT: controller heartbeat lost"), std::string::npos) << rig.bridge->output();
  for (const robot_state_t& s : rig.states.messages()) {
    for (int i = 0; i < 7; ++i) ASSERT_LE(std::abs(s.dq_cmd[i]), kDqMax[i]);
  }
  EXPECT_EQ(rig.bridge->Stop(), 0) << rig.bridge->output();
}

TEST(BridgeProcess, BadCommandsNeverMoveTheRobotAndAreCounted) {
  Rig rig;
  ASSERT_TRUE(rig.states.WaitForCount(10, 20.0)) << rig.bridge->output();
  const int64_t session = rig.Arm();
  ASSERT_GT(session, 0);
  const std::optional<heartbeat_t> before = WaitForHeartbeat(rig.heartbeats, "robot_bridge", 10.0);
  ASSERT_TRUE(before);
  auto cmd = [&](int64_t seq) {
    gripper_cmd_t c{};
    c.header = {WallUtime(), seq, "C"};
    c.session = session;
    c.twist_frame = gripper_cmd_t::FRAME_C;
    c.v[0] = 0.02;
    c.mac_size = 0;
    return c;
  };
  std::vector<gripper_cmd_t> bad;
  gripper_cmd_t wrong_session = cmd(1);
  wrong_session.session = session + 1;
  bad.push_back(wrong_session);
  gripper_cmd_t huge = cmd(2);
  huge.v[0] = 50.0;
  bad.push_back(huge);
  gripper_cmd_t stale = cmd(3);
  stale.header.utime -= 5'000'000;
  bad.push_back(stale);
  gripper_cmd_t future = cmd(4);
  future.header.utime += 5'000'000;
  bad.push_back(future);
  gripper_cmd_t frame = cmd(5);
  frame.twist_frame = 7;
  bad.push_back(frame);
  // Signed with the bridge's key: each is judged by the gate, not the mac check.
  for (const gripper_cmd_t& c : bad) rig.test.node.Publish("GRIPPER_CMD", SignedWithHostKey(c));
  gripper_cmd_t nan = cmd(6);
  nan.w[2] = std::nan("");
  rig.test.node.Publish("GRIPPER_CMD", SignedWithHostKey(nan));    // rejected at the wire check
  const uint8_t garbage[5] = {1, 2, 3, 4, 5};
  rig.test.node.PublishRaw("GRIPPER_CMD", garbage, sizeof(garbage));  // rejected at the wire check

  ASSERT_TRUE(WaitForHeartbeat(rig.heartbeats, "robot_bridge", 10.0, [&](const heartbeat_t& h) {
    return h.rejected >= before->rejected + 2 && h.dropped >= before->dropped + 1;
  })) << rig.bridge->output();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (const robot_state_t& s : rig.states.messages()) {
    for (int i = 0; i < 7; ++i) ASSERT_EQ(s.dq_cmd[i], 0.0) << "the robot moved";
  }
  EXPECT_TRUE(rig.bridge->running());
  EXPECT_EQ(rig.bridge->Stop(), 0);
}

}  // namespace
}  // namespace femservo::testing

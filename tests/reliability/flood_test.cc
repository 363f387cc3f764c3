// Hostile input, first part: for 10 s every channel robot_bridge and the
// controller subscribe to gets hostile bytes (hostile_bytes.h) at 10x its
// normal rate. Both real processes stay up, keep publishing at their rate
// (wide margins: this host is noisy), keep working together, and count
// what they rejected.
#include <algorithm>
#include <cstdio>
#include <map>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/bridge_cmd_t.hpp"
#include "femservo/deformation_model_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/reliability/command_rig.h"
#include "tests/reliability/hostile_bytes.h"

namespace femservo::testing {
namespace {

constexpr double kFloodSeconds = 10.0;
constexpr double kStateRate = 1000.0;   // Hz, the bridge's default ROBOT_STATE rate
constexpr double kControlRate = 60.0;   // Hz, the controller's default

template <class Msg>
std::vector<uint8_t> Encode(Msg m) {
  m.header.frame = "C";
  std::vector<uint8_t> bytes(static_cast<size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

struct Target {
  std::string channel;
  bool to_bridge;   // who subscribes: robot_bridge, else the controller
  double rate;      // Hz, 10x the channel's normal rate
  std::unique_ptr<HostileBytes> bytes;
  double due = 0.0;
  int64_t sent = 0;
};

template <class Msg, class Other>
std::unique_ptr<HostileBytes> Hostile(const char* type, uint32_t seed) {
  return std::make_unique<HostileBytes>(*wire::FindType(type), Encode(Msg{}), Encode(Other{}), seed);
}

/// Heartbeats of `name` with utime in [t0, t1]: the largest gap between them, s.
double MaxHeartbeatGap(const std::vector<heartbeat_t>& all, const std::string& name, int64_t t0, int64_t t1) {
  int64_t last = t0, gap = 0;
  for (const heartbeat_t& h : all) {
    if (h.name != name || h.header.utime < t0 || h.header.utime > t1) continue;
    gap = std::max(gap, h.header.utime - last);
    last = h.header.utime;
  }
  return 1e-6 * static_cast<double>(std::max(gap, t1 - last));
}

TEST(Flood, BridgeAndControllerStayUpAndOnRateUnderHostileBytesOnEveryInput) {
  TempDir keys;
  const std::string key_file = WriteKeyFile(keys, "command.key");
  BridgeRig rig(key_file, kStateRate);
  Collector<gripper_cmd_t> cmds(rig.test.node, "GRIPPER_CMD");
  const int64_t session = rig.Arm();
  ASSERT_GT(session, 0) << rig.bridge->output();
  std::unique_ptr<TestProcess> controller = rig.StartController(key_file);
  // The controller, without a task, streams signed explicit stops; the bridge accepts them.
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().last_cmd_seq > 10;
  }, 30.0)) << controller->output() << rig.bridge->output();
  const heartbeat_t bridge_before = rig.Heartbeat();
  const std::optional<heartbeat_t> controller_before = WaitForHeartbeat(rig.heartbeats, "controller", 5.0);
  ASSERT_TRUE(controller_before);

  std::vector<Target> targets;
  targets.push_back({"GRIPPER_CMD", true, 10 * kControlRate, Hostile<gripper_cmd_t, heartbeat_t>("gripper_cmd_t", 1)});
  targets.push_back({"BRIDGE_CMD", true, 10.0, Hostile<bridge_cmd_t, gripper_cmd_t>("bridge_cmd_t", 2)});
  targets.push_back({"HEARTBEAT", true, 10 * 4.0, Hostile<heartbeat_t, bridge_cmd_t>("heartbeat_t", 3)});
  targets.push_back({"FEATURE_POINTS", false, 10 * 30.0, Hostile<feature_points_t, deformation_model_t>("feature_points_t", 4)});
  targets.push_back({"DEFORMATION_MODEL", false, 10 * 30.0, Hostile<deformation_model_t, feature_points_t>("deformation_model_t", 5)});
  targets.push_back({"TASK", false, 10.0, Hostile<task_t, robot_state_t>("task_t", 6)});
  targets.push_back({"ROBOT_STATE", false, 10 * kStateRate, Hostile<robot_state_t, task_t>("robot_state_t", 7)});

  rig.states.Clear();
  cmds.Clear();
  const int64_t t0 = WallUtime();
  const double start = MonotonicSeconds();
  double last = start;
  while (MonotonicSeconds() - start < kFloodSeconds) {
    const double now = MonotonicSeconds();
    for (Target& t : targets) {
      t.due += t.rate * (now - last);
      for (; t.due >= 1.0; t.due -= 1.0) {
        const std::vector<uint8_t>& b = t.bytes->Next();
        rig.test.node.PublishRaw(t.channel, b.data(), b.size());
        ++t.sent;
      }
    }
    last = now;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const double flood = MonotonicSeconds() - start;
  const int64_t t1 = WallUtime();
  const std::vector<robot_state_t> states = rig.states.messages();
  const std::vector<gripper_cmd_t> commands = cmds.messages();

  int64_t to_bridge = 0, to_controller = 0;
  for (const Target& t : targets) (t.to_bridge ? to_bridge : to_controller) += t.sent;
  EXPECT_GT(to_controller, 0.5 * flood * (10 * (kStateRate + 61.0)));  // the flood itself kept its rate
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the next heartbeats count everything
  const heartbeat_t bridge_after = rig.Heartbeat();
  const std::optional<heartbeat_t> controller_after = WaitForHeartbeat(
      rig.heartbeats, "controller", 10.0, [t1](const heartbeat_t& h) { return h.header.utime > t1; });
  ASSERT_TRUE(controller_after) << controller->output();
  EXPECT_TRUE(rig.bridge->running());
  EXPECT_TRUE(controller->running());

  // Still publishing at their rates: ROBOT_STATE 1 kHz, GRIPPER_CMD 60 Hz,
  // HEARTBEAT 2 Hz. Margins are wide: this test's own receiver, flooded too,
  // may lose some.
  const double state_rate = static_cast<double>(states.size()) / flood;
  const double cmd_rate = static_cast<double>(commands.size()) / flood;
  EXPECT_GT(state_rate, 0.3 * kStateRate);
  EXPECT_GT(cmd_rate, 0.3 * kControlRate);
  EXPECT_LT(MaxHeartbeatGap(rig.heartbeats.messages(), "robot_bridge", t0, t1), 3.0);
  EXPECT_LT(MaxHeartbeatGap(rig.heartbeats.messages(), "controller", t0, t1), 3.0);
  // Still working together: the bridge kept accepting the controller's signed commands.
  ASSERT_FALSE(states.empty());
  const int64_t accepted = states.back().last_cmd_seq - states.front().last_cmd_seq;
  EXPECT_GT(accepted, 0.3 * kControlRate * flood);
  EXPECT_TRUE(NeverMoved(states));
  for (const gripper_cmd_t& c : commands) EXPECT_EQ(c.mac_size, 32);
  // And they counted the flood.
  const int64_t bridge_rejected = bridge_after.rejected - bridge_before.rejected;
  const int64_t controller_rejected = controller_after->rejected - controller_before->rejected;
  EXPECT_GT(bridge_rejected, to_bridge / 2);
  EXPECT_GT(controller_rejected, to_controller / 2);
  EXPECT_LE(bridge_rejected, to_bridge);
  EXPECT_LE(controller_rejected, to_controller);
  std::printf("flood %.1f s: bridge rejected %lld of %lld, controller %lld of %lld; ROBOT_STATE %.0f Hz, "
              "GRIPPER_CMD %.0f Hz, %lld commands accepted\n",
              flood, static_cast<long long>(bridge_rejected), static_cast<long long>(to_bridge),
              static_cast<long long>(controller_rejected), static_cast<long long>(to_controller), state_rate,
              cmd_rate, static_cast<long long>(accepted));
  EXPECT_EQ(controller->Stop(), 0) << controller->output();
  EXPECT_EQ(rig.bridge->Stop(), 0) << rig.bridge->output();
}

}  // namespace
}  // namespace femservo::testing

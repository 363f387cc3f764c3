// Command authority (issue 9) at process level: with a key_file, only
// commands with a valid mac reach robot_bridge's gate, and the gate still
// refuses replays and other sessions; the real controller with the key moves
// the robot, one with another key does not; a readable key stops a process.
#include <cstdio>
#include <fstream>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/gripper_cmd_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/runtime/clock.h"
#include "procs/runtime/message_auth.h"
#include "tests/harness/fake_servo_inputs.h"
#include "tests/reliability/command_rig.h"

namespace femservo::testing {
namespace {

void Sleep(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

TEST(CommandAuthority, CommandsWithoutAValidMacAreRejectedAndNeverMoveTheRobot) {
  TempDir keys;
  const std::string key_file = WriteKeyFile(keys, "command.key");
  const CommandKey wrong_key = CommandKey::Generate();
  BridgeRig rig(key_file);
  const int64_t session = rig.Arm();
  ASSERT_GT(session, 0) << rig.bridge->output();
  const CommandKey key = CommandKey::LoadFile(key_file);
  const heartbeat_t before = rig.Heartbeat();

  // Four kinds of forgery, each well formed and otherwise acceptable (right
  // session, fresh, in order): no mac, another key's mac, random mac bytes,
  // a valid mac on a command altered after signing.
  constexpr int kPerKind = 250;
  std::mt19937 rng(9);
  int sent = 0;
  for (int i = 0; i < kPerKind; ++i) {
    for (int kind = 0; kind < 4; ++kind) {
      gripper_cmd_t c = MotionCmd(session, 1 + sent);
      if (kind == 1) SignMessage(wrong_key, &c);
      if (kind == 2) {
        c.mac_size = 32;
        c.mac.resize(32);
        for (uint8_t& b : c.mac) b = static_cast<uint8_t>(rng());
      }
      if (kind == 3) {
        SignMessage(key, &c);
        c.v[0] = 0.05;
      }
      rig.test.node.Publish("GRIPPER_CMD", c);
      ++sent;
    }
    Sleep(0.004);  // ~1 kHz: no loss on the loopback, so every one must be counted
  }
  ASSERT_TRUE(WaitForHeartbeat(rig.heartbeats, "robot_bridge", 10.0, [&](const heartbeat_t& h) {
    return h.rejected >= before.rejected + sent;
  })) << rig.bridge->output();
  const heartbeat_t after = rig.Heartbeat();
  EXPECT_EQ(after.rejected - before.rejected, sent);
  EXPECT_EQ(after.dropped, before.dropped) << "a forged command reached the gate";
  const std::vector<robot_state_t> states = rig.states.messages();
  EXPECT_TRUE(NeverMoved(states)) << "the robot moved";
  EXPECT_EQ(states.back().last_cmd_seq, -1);
  EXPECT_EQ(states.back().mode, robot_state_t::MODE_ARMED);
  std::printf("rejected unauthenticated commands: %lld of %d (%.0f %%), none reached the gate\n",
              static_cast<long long>(after.rejected - before.rejected), sent,
              100.0 * static_cast<double>(after.rejected - before.rejected) / sent);
  EXPECT_EQ(rig.bridge->Stop(), 0) << rig.bridge->output();
}

TEST(CommandAuthority, SignedReplaysAndOtherSessionsAreDroppedByTheGate) {
  TempDir keys;
  const std::string key_file = WriteKeyFile(keys, "command.key");
  BridgeRig rig(key_file);
  const int64_t session = rig.Arm();
  ASSERT_GT(session, 0) << rig.bridge->output();
  const CommandKey key = CommandKey::LoadFile(key_file);

  // A signed explicit stop: accepted (it does not move an armed robot).
  gripper_cmd_t stop = MotionCmd(session, 10);
  stop.stop = true;
  SignMessage(key, &stop);
  rig.test.node.Publish("GRIPPER_CMD", stop);
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().last_cmd_seq == 10;
  }, 10.0)) << rig.bridge->output();
  const heartbeat_t before = rig.Heartbeat();

  std::vector<gripper_cmd_t> bad;
  for (int i = 0; i < 3; ++i) bad.push_back(stop);  // replayed as recorded
  gripper_cmd_t older_seq = MotionCmd(session, 9);
  bad.push_back(older_seq);
  gripper_cmd_t older_utime = MotionCmd(session, 11);
  older_utime.header.utime = stop.header.utime - 1000;
  older_utime.source_utime = older_utime.header.utime - 1000;
  bad.push_back(older_utime);
  gripper_cmd_t other_session = MotionCmd(session + 1, 12);
  bad.push_back(other_session);
  gripper_cmd_t old_session = MotionCmd(session - 1, 13);
  bad.push_back(old_session);
  for (gripper_cmd_t& c : bad) {
    if (c.mac_size == 0) SignMessage(key, &c);
    rig.test.node.Publish("GRIPPER_CMD", c);
    Sleep(0.005);
  }
  ASSERT_TRUE(WaitForHeartbeat(rig.heartbeats, "robot_bridge", 10.0, [&](const heartbeat_t& h) {
    return h.dropped >= before.dropped + static_cast<int64_t>(bad.size());
  })) << rig.bridge->output();
  const heartbeat_t after = rig.Heartbeat();
  EXPECT_EQ(after.dropped - before.dropped, static_cast<int64_t>(bad.size()));
  EXPECT_EQ(after.rejected, before.rejected) << "a correctly signed command failed its mac check";
  const std::vector<robot_state_t> states = rig.states.messages();
  EXPECT_TRUE(NeverMoved(states)) << "the robot moved";
  EXPECT_EQ(states.back().last_cmd_seq, 10);
  EXPECT_EQ(rig.bridge->Stop(), 0) << rig.bridge->output();
}

TEST(CommandAuthority, TheControllerWithTheKeyMovesTheRobotOneWithAnotherKeyDoesNot) {
  TempDir keys;
  const std::string key_file = WriteKeyFile(keys, "command.key");
  const std::string other_key = WriteKeyFile(keys, "other.key");
  BridgeRig rig(key_file);
  Collector<gripper_cmd_t> cmds(rig.test.node, "GRIPPER_CMD");
  const int64_t session = rig.Arm();
  ASSERT_GT(session, 0) << rig.bridge->output();
  FakeServoInputs inputs(rig.test.node);
  const heartbeat_t before = rig.Heartbeat();

  std::unique_ptr<TestProcess> impostor = rig.StartController(other_key);
  ASSERT_TRUE(WaitForHeartbeat(rig.heartbeats, "controller", 20.0)) << impostor->output();
  rig.test.node.Publish("TASK", TaskSignedWith(other_key));
  ASSERT_TRUE(cmds.WaitFor([&](const std::vector<gripper_cmd_t>& all) {
    return !all.empty() && !all.back().stop && all.back().session == session;
  }, 10.0)) << impostor->output();
  Sleep(1.0);  // ~60 signed motion commands under the wrong key
  const heartbeat_t during = rig.Heartbeat();
  EXPECT_GE(during.rejected - before.rejected, 20) << rig.bridge->output();
  EXPECT_TRUE(NeverMoved(rig.states.messages())) << "a controller with another key moved the robot";
  EXPECT_EQ(impostor->Stop(), 0) << impostor->output();

  cmds.Clear();
  std::unique_ptr<TestProcess> controller = rig.StartController(key_file);
  ASSERT_TRUE(cmds.WaitForCount(1, 20.0)) << controller->output();
  rig.test.node.Publish("TASK", TaskSignedWith(key_file));
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().mode == robot_state_t::MODE_RUNNING && MaxDqCmd(all.back()) > 1e-4;
  }, 20.0)) << rig.bridge->output() << controller->output();
  for (const gripper_cmd_t& c : cmds.messages()) {
    EXPECT_EQ(c.mac_size, 32);
    EXPECT_FALSE(CheckMessageMac(CommandKey::LoadFile(key_file), c));
  }
  EXPECT_EQ(controller->Stop(), 0) << controller->output();
  EXPECT_EQ(rig.bridge->Stop(), 0) << rig.bridge->output();
}

TEST(CommandAuthority, AKeyFileOthersCanReadStopsTheProcessAtStart) {
  TempDir keys;
  const std::string readable = WriteKeyFile(keys, "readable.key", 0644);
  const std::string url = UniqueLcmUrl();
  {
    std::ofstream cfg(keys.File("bridge.yaml"));
    cfg << "key_file: " << readable << "\n";
  }
  TestProcess bridge({BinaryPath("femservo_robot_bridge"), "--config", keys.File("bridge.yaml"), "--lcm-url", url});
  EXPECT_EQ(bridge.Wait(20.0), 2) << bridge.output();
  EXPECT_NE(bridge.output().find(readable), std::string::npos) << bridge.output();
  EXPECT_NE(bridge.output().find("mode 0644"), std::string::npos) << bridge.output();

  TestProcess controller({BinaryPath("femservo_controller"), "--key-file", readable, "--lcm-url", url});
  EXPECT_EQ(controller.Wait(20.0), 2) << controller.output();
  EXPECT_NE(controller.output().find(readable), std::string::npos) << controller.output();

  const std::string missing = keys.File("missing.key");
  TestProcess no_file({BinaryPath("femservo_robot_bridge"), "--key-file", missing, "--lcm-url", url});
  EXPECT_EQ(no_file.Wait(20.0), 2) << no_file.output();
  EXPECT_NE(no_file.output().find(missing), std::string::npos) << no_file.output();
}

}  // namespace
}  // namespace femservo::testing

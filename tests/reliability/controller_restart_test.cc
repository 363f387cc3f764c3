// A restarted controller (same session, seq from 1 again) is followed by the
// armed bridge without re-arming; replays, even after a forged HEARTBEAT
// claiming a new instance, are not.
#include <cstdio>
#include <thread>

#include <gtest/gtest.h>

#include "procs/runtime/clock.h"
#include "tests/harness/fake_servo_inputs.h"
#include "tests/reliability/command_rig.h"

namespace femservo::testing {
namespace {

TEST(ControllerRestart, TheArmedBridgeFollowsTheNewInstanceButNoReplay) {
  TempDir keys;
  const std::string key_file = WriteKeyFile(keys, "command.key");
  BridgeRig rig(key_file);
  Collector<gripper_cmd_t> cmds(rig.test.node, "GRIPPER_CMD");
  const int64_t session = rig.Arm();
  ASSERT_GT(session, 0) << rig.bridge->output();
  FakeServoInputs inputs(rig.test.node);

  // The first instance, without a task, streams explicit stops: accepted,
  // the robot stays armed and at rest.
  std::unique_ptr<TestProcess> first = rig.StartController(key_file);
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().last_cmd_seq >= 120;
  }, 30.0)) << first->output() << rig.bridge->output();
  EXPECT_EQ(first->Stop(), 0) << first->output();
  const robot_state_t at_exit = rig.states.messages().back();
  ASSERT_EQ(at_exit.mode, robot_state_t::MODE_ARMED);
  const int64_t old_seq = at_exit.last_cmd_seq;
  std::printf("first instance stopped at seq %lld\n", static_cast<long long>(old_seq));

  const int64_t second_start = WallUtime();
  std::unique_ptr<TestProcess> second = rig.StartController(key_file);
  // Accepted from its first commands: last_cmd_seq goes back to small values.
  // Before the fix they were dropped as out of order until seq passed old_seq.
  ASSERT_TRUE(rig.states.WaitFor([&](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().last_cmd_seq > 0 && all.back().last_cmd_seq < old_seq / 2;
  }, 20.0)) << "old seq " << old_seq << "\n" << second->output() << rig.bridge->output();
  rig.test.node.Publish("TASK", TaskSignedWith(key_file));
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().mode == robot_state_t::MODE_RUNNING && MaxDqCmd(all.back()) > 1e-4;
  }, 20.0)) << second->output() << rig.bridge->output();

  // Replays of the second instance's own commands, recorded on the network,
  // first as they are, then after a forged HEARTBEAT with another pid.
  std::vector<gripper_cmd_t> recorded;
  ASSERT_TRUE(cmds.WaitFor([&](const std::vector<gripper_cmd_t>& all) {
    recorded.clear();
    for (const gripper_cmd_t& c : all) {
      if (c.header.utime > second_start) recorded.push_back(c);
    }
    return recorded.size() >= 10;
  }, 10.0));
  const heartbeat_t before = rig.Heartbeat();
  const size_t from_state = rig.states.messages().size();
  for (size_t i = 0; i < 5; ++i) rig.test.node.Publish("GRIPPER_CMD", recorded[recorded.size() - 1 - i]);
  heartbeat_t forged{};
  forged.header.utime = WallUtime();
  forged.name = "controller";
  forged.host = "elsewhere";
  forged.pid = 4242;
  forged.state = heartbeat_t::STATE_RUNNING;
  rig.test.node.Publish("HEARTBEAT", forged);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  for (size_t i = 0; i < 5; ++i) rig.test.node.Publish("GRIPPER_CMD", recorded[recorded.size() - 1 - i]);
  ASSERT_TRUE(WaitForHeartbeat(rig.heartbeats, "robot_bridge", 10.0, [&](const heartbeat_t& h) {
    return h.dropped >= before.dropped + 10;
  })) << rig.bridge->output();
  // The bridge kept following the live controller, in order.
  const std::vector<robot_state_t> states = rig.states.messages();
  for (size_t i = from_state + 1; i < states.size(); ++i) {
    ASSERT_GE(states[i].last_cmd_seq, states[i - 1].last_cmd_seq) << "a replayed command was accepted";
  }
  EXPECT_EQ(states.back().mode, robot_state_t::MODE_RUNNING);
  EXPECT_EQ(second->Stop(), 0) << second->output();
  EXPECT_EQ(rig.bridge->Stop(), 0) << rig.bridge->output();
}

}  // namespace
}  // namespace femservo::testing

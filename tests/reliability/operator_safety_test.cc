// Issue 20 at process level, through the operator's own tools: only a signed,
// fresh ARM that answers the bridge's challenge clears a fault; a latched
// fault is in `femservo status` and ends `femservo task` at once, saying why;
// and the ARM that clears it does not bring the abandoned task back.
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/bridge_cmd_t.hpp"
#include "femservo/control_status_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/harness/arm_bridge.h"
#include "tests/harness/fake_servo_inputs.h"
#include "tests/harness/test_key.h"
#include "tests/reliability/command_rig.h"

namespace femservo::testing {
namespace {

void Sleep(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// A signed GRIPPER_CMD of `session` beyond the Cartesian limits: the gate
// takes it as a broken controller of this session and latches a fault.
void LatchOutOfRangeFault(BridgeRig& rig, int64_t session) {
  gripper_cmd_t c = MotionCmd(session, 1'000'000'000);
  c.v[0] = 5.0;  // m/s, beyond the Panda's 1.7
  rig.test.node.Publish("GRIPPER_CMD", SignedWithHostKey(c));
}

bool InFault(BridgeRig& rig, double timeout) {
  return rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().mode == robot_state_t::MODE_FAULT;
  }, timeout);
}

TEST(OperatorSafety, OnlyASignedFreshArmAnsweringTheChallengeClearsAFault) {
  BridgeRig rig("");  // the host key, as by default
  Collector<bridge_cmd_t> arms(rig.test.node, "BRIDGE_CMD");
  const int64_t session = rig.Arm();
  ASSERT_GT(session, 0) << rig.bridge->output();
  ASSERT_TRUE(arms.WaitForCount(1, 5.0));
  const bridge_cmd_t accepted = arms.messages().front();  // signed, taken once
  LatchOutOfRangeFault(rig, session);
  ASSERT_TRUE(InFault(rig, 10.0)) << rig.bridge->output();
  Sleep(0.5);  // at rest
  const heartbeat_t before = rig.Heartbeat();
  const robot_state_t at_fault = rig.states.messages().back();
  ASSERT_EQ(at_fault.fault, "command beyond the Cartesian limits");
  const size_t from = rig.states.size();

  // 1,000 ARMs in five kinds: unsigned, another key's mac, random mac bytes,
  // the ARM accepted earlier replayed as recorded, and a correctly signed one
  // answering the current challenge but dated a minute ago.
  const CommandKey other = CommandKey::Generate();
  std::mt19937 rng(20);
  constexpr int kPerKind = 200;
  int sent = 0;
  for (int i = 0; i < kPerKind; ++i) {
    const int64_t nonce = rig.states.messages().back().arm_nonce;
    for (int kind = 0; kind < 5; ++kind) {
      bridge_cmd_t arm{};
      if (kind == 0) {
        arm = SignedArm(HostKey(), nonce);
        arm.mac_size = 0;
        arm.mac.clear();
      } else if (kind == 1) {
        arm = SignedArm(other, nonce);
      } else if (kind == 2) {
        arm = SignedArm(HostKey(), nonce);
        for (uint8_t& b : arm.mac) b = static_cast<uint8_t>(rng());
      } else if (kind == 3) {
        arm = accepted;
      } else {
        arm = SignedArm(HostKey(), nonce);
        arm.header.utime -= 60'000'000;
        arm.mac_size = 0;
        arm.mac.clear();
        arm = SignedWithHostKey(arm);
      }
      rig.test.node.Publish("BRIDGE_CMD", arm);
      ++sent;
    }
    Sleep(0.005);
  }
  ASSERT_TRUE(rig.states.WaitFor([&](const std::vector<robot_state_t>& all) {
    return all.back().arms_refused >= at_fault.arms_refused + sent;
  }, 20.0)) << rig.bridge->output();
  const heartbeat_t after = rig.Heartbeat();
  const robot_state_t last = rig.states.messages().back();
  EXPECT_EQ(last.arms_refused - at_fault.arms_refused, sent);
  EXPECT_EQ(after.rejected - before.rejected, sent);
  std::printf("forged, replayed, unsigned and stale ARMs refused: %lld of %d (%.0f %%); last reason: %s\n",
              static_cast<long long>(last.arms_refused - at_fault.arms_refused), sent,
              100.0 * static_cast<double>(last.arms_refused - at_fault.arms_refused) / sent, last.arm_refusal.c_str());
  const std::vector<robot_state_t> states = rig.states.messages();
  for (size_t i = from; i < states.size(); ++i) {
    ASSERT_EQ(states[i].mode, robot_state_t::MODE_FAULT) << "a refused ARM cleared the fault";
    ASSERT_EQ(MaxDqCmd(states[i]), 0.0) << "the robot moved";
    ASSERT_EQ(states[i].session, session);
  }
  // The bridge logged the refusals rate-limited, not 1,000 lines.
  const std::string log = rig.bridge->output();
  size_t lines = 0;
  for (size_t at = log.find("ARM refused"); at != std::string::npos; at = log.find("ARM refused", at + 1)) ++lines;
  EXPECT_GE(lines, 1u);
  EXPECT_LT(lines, 50u);

  // The operator's own ARM works, and says what it cleared.
  TestProcess arm({BinaryPath("femservo"), "arm", "--lcm-url", rig.url, "--reason", "test"});
  ASSERT_EQ(arm.Wait(20.0), 0) << arm.output() << log;
  EXPECT_NE(arm.output().find("cleared the fault 'command beyond the Cartesian limits'"), std::string::npos)
      << arm.output();
  // A wrong key is told why.
  TempDir keys;
  const std::string wrong = WriteKeyFile(keys, "wrong.key");
  TestProcess bad({BinaryPath("femservo"), "arm", "--lcm-url", rig.url, "--key-file", wrong});
  EXPECT_EQ(bad.Wait(20.0), 1) << bad.output();
  EXPECT_NE(bad.output().find("refused by robot_bridge: ARM bad mac"), std::string::npos) << bad.output();
  EXPECT_EQ(rig.bridge->Stop(), 0) << rig.bridge->output();
}

TEST(OperatorSafety, AFaultIsShownEverywhereEndsTheTaskAndTheNextArmDoesNotResumeIt) {
  BridgeRig rig("");
  Collector<control_status_t> status(rig.test.node, "CONTROL_STATUS");
  FakeServoInputs inputs(rig.test.node);
  std::unique_ptr<TestProcess> controller = rig.StartController("");
  ASSERT_TRUE(WaitForHeartbeat(rig.heartbeats, "controller", 20.0)) << controller->output();
  TestProcess arm({BinaryPath("femservo"), "arm", "--lcm-url", rig.url});
  ASSERT_EQ(arm.Wait(20.0), 0) << arm.output() << rig.bridge->output();
  TestProcess task({BinaryPath("femservo"), "task", "--lcm-url", rig.url, "--features", "5", "--target", "0,0,0.5",
                    "--wait", "60"});
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().mode == robot_state_t::MODE_RUNNING && MaxDqCmd(all.back()) > 1e-4;
  }, 20.0)) << task.output() << controller->output();
  const int64_t session = rig.states.messages().back().session;

  LatchOutOfRangeFault(rig, session);
  ASSERT_TRUE(InFault(rig, 10.0)) << rig.bridge->output();
  const double t_fault = MonotonicSeconds();
  // femservo task says why and gives up at once (within a second, on an idle host).
  const int task_rc = task.Wait(20.0);
  const double t_task = MonotonicSeconds() - t_fault;
  EXPECT_EQ(task_rc, 1) << task.output();
  EXPECT_NE(task.output().find("robot_bridge FAULT: command beyond the Cartesian limits"), std::string::npos)
      << task.output();
  EXPECT_LT(t_task, 5.0) << "wide margin for a loaded host";
  std::printf("femservo task exited %.2f s after the fault was seen in ROBOT_STATE\n", t_task);

  // femservo status: DETAIL says it.
  TestProcess st({BinaryPath("femservo"), "status", "--lcm-url", rig.url, "--duration", "1.5"});
  ASSERT_EQ(st.Wait(20.0), 0) << st.output();
  EXPECT_NE(st.output().find("FAULT: command beyond the Cartesian limits"), std::string::npos) << st.output();
  // The bridge's log: one line for the latch, with its reason.
  const std::string log = rig.bridge->output();
  size_t lines = 0;
  for (size_t at = log.find("FAULT: command beyond"); at != std::string::npos; at = log.find("FAULT: command beyond", at + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, 1u) << log;
  // Again with a task nobody follows (no --wait, so no STOP from the tool):
  // the controller itself must drop it on the fault, saying why...
  TestProcess rearm({BinaryPath("femservo"), "arm", "--lcm-url", rig.url});
  ASSERT_EQ(rearm.Wait(20.0), 0) << rearm.output();
  TestProcess unfollowed({BinaryPath("femservo"), "task", "--lcm-url", rig.url, "--features", "5", "--target",
                          "0,0,0.5"});
  ASSERT_EQ(unfollowed.Wait(20.0), 0) << unfollowed.output();
  ASSERT_TRUE(rig.states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().mode == robot_state_t::MODE_RUNNING && MaxDqCmd(all.back()) > 1e-4;
  }, 20.0)) << controller->output();
  LatchOutOfRangeFault(rig, rig.states.messages().back().session);
  ASSERT_TRUE(InFault(rig, 10.0)) << rig.bridge->output();
  ASSERT_TRUE(status.WaitFor([](const std::vector<control_status_t>& s) {
    return !s.empty() && s.back().state == control_status_t::STATE_STOPPED &&
           s.back().reason.find("robot_bridge fault: command beyond the Cartesian limits") != std::string::npos;
  }, 10.0)) << controller->output();

  // ...so that the operator's re-arm leaves the robot waiting for a new task.
  TestProcess again({BinaryPath("femservo"), "arm", "--lcm-url", rig.url});
  ASSERT_EQ(again.Wait(20.0), 0) << again.output();
  const size_t from = rig.states.size();
  Sleep(2.0);
  const std::vector<robot_state_t> states = rig.states.messages();
  ASSERT_GT(states.size(), from + 100);
  for (size_t i = from; i < states.size(); ++i) {
    ASSERT_NE(states[i].mode, robot_state_t::MODE_RUNNING) << "the abandoned task came back after the re-arm";
    ASSERT_EQ(MaxDqCmd(states[i]), 0.0) << "the robot moved after the re-arm";
  }
  EXPECT_EQ(controller->Stop(), 0) << controller->output();
  EXPECT_EQ(rig.bridge->Stop(), 0) << rig.bridge->output();
}

}  // namespace
}  // namespace femservo::testing

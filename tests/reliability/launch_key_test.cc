// femservo launch with a deployment's key_file: every process gets it, so
// the controller signs and robot_bridge checks; a readable key stops the
// launch before anything starts.
#include <csignal>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "procs/runtime/clock.h"
#include "tests/reliability/command_rig.h"

namespace femservo::testing {
namespace {

std::string WriteDeployment(const TempDir& dir, const std::string& url, const std::string& key_file) {
  {
    std::ofstream bridge(dir.File("bridge.yaml"));
    bridge << "auto_arm: true\nstate_rate: 200\nworkspace: {min: [0.1, -0.6, 0.05], max: [0.9, 0.6, 0.9]}\n";
    std::ofstream(dir.File("controller.yaml")) << "workspace: {min: [0.1, -0.6, 0.05], max: [0.9, 0.6, 0.9]}\n";
  }
  const std::string path = dir.File("deploy.yaml");
  std::ofstream d(path);
  d << "name: keyed\nlcm_url: \"" << url << "\"\nkey_file: " << key_file << "\n"
    << "processes:\n"
    << "  - {name: robot_bridge, binary: femservo_robot_bridge, config: bridge.yaml}\n"
    << "  - {name: controller, binary: femservo_controller, config: controller.yaml}\n";
  return path;
}

TEST(LaunchWithKey, TheControllerSignsAndTheBridgeChecks) {
  TempDir dir;
  const std::string key_file = WriteKeyFile(dir, "command.key");
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<robot_state_t> states(test.node, "ROBOT_STATE");
  Collector<gripper_cmd_t> cmds(test.node, "GRIPPER_CMD");
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestProcess launch({BinaryPath("femservo"), "launch", WriteDeployment(dir, url, key_file), "--quiet"});
  // The bridge (auto-armed) accepts the controller's commands: they carry a valid mac.
  ASSERT_TRUE(states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().last_cmd_seq > 10;
  }, 40.0)) << launch.output();
  ASSERT_FALSE(cmds.messages().empty());
  EXPECT_EQ(cmds.messages().back().mac_size, 32);
  // And the bridge has the key: an unsigned command is rejected.
  const std::optional<heartbeat_t> before = WaitForHeartbeat(heartbeats, "robot_bridge", 10.0);
  ASSERT_TRUE(before);
  for (int i = 0; i < 5; ++i) test.node.Publish("GRIPPER_CMD", MotionCmd(states.messages().back().session, 1'000'000 + i));
  EXPECT_TRUE(WaitForHeartbeat(heartbeats, "robot_bridge", 10.0, [&](const heartbeat_t& h) {
    return h.rejected >= before->rejected + 5;
  })) << launch.output();
  EXPECT_TRUE(NeverMoved(states.messages()));
  // Ctrl-C only once the launcher has seen everything running (a stop during
  // start-up is reported as a failed start).
  const double t0 = MonotonicSeconds();
  while (launch.output().find("process(es) running") == std::string::npos && MonotonicSeconds() - t0 < 30.0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  launch.Signal(SIGINT);
  EXPECT_EQ(launch.Wait(30.0), 0) << launch.output();
}

TEST(LaunchWithKey, AReadableKeyStopsTheLaunchBeforeAnythingStarts) {
  TempDir dir;
  const std::string key_file = WriteKeyFile(dir, "command.key", 0640);
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestProcess launch({BinaryPath("femservo"), "launch", WriteDeployment(dir, url, key_file), "--quiet"});
  EXPECT_EQ(launch.Wait(30.0), 1) << launch.output();
  EXPECT_NE(launch.output().find(key_file), std::string::npos) << launch.output();
  EXPECT_NE(launch.output().find("mode 0640"), std::string::npos) << launch.output();
  EXPECT_TRUE(heartbeats.messages().empty()) << "a process was started";
}

}  // namespace
}  // namespace femservo::testing

// Issue 20, femservo launch as a lab runs it: `launch 2>&1 | tee launch.log`
// whose reader dies, then Ctrl-C — no child is killed by the dead pipe, the
// robot comes to rest and every child exits 0, and the shutdown is on record
// in the session folder; the shipped one-host deployment authenticates by
// default, so unsigned or copied-session commands are all refused; a child
// whose config is bad makes the launch fail at once with that child's error;
// and launch takes its URL as every other command does.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/bridge_cmd_t.hpp"
#include "procs/runtime/clock.h"
#include "procs/runtime/message_auth.h"
#include "tests/harness/test_key.h"
#include "tests/reliability/command_rig.h"

namespace femservo::testing {
namespace {

void Sleep(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The session folder the launcher made under `log_dir` ("" until it exists).
std::string SessionFolder(const std::string& log_dir) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(log_dir, ec)) {
    if (e.is_directory() && e.path().string().find(".launch") != std::string::npos) return e.path().string();
  }
  return "";
}

// The children of `pid` whose command name is `comm`.
std::vector<int> ChildrenNamed(int pid, const std::string& comm) {
  std::vector<int> out;
  std::stringstream children(Read("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children"));
  for (int child; children >> child;) {
    std::string name = Read("/proc/" + std::to_string(child) + "/comm");
    while (!name.empty() && name.back() == '\n') name.pop_back();
    if (name == comm) out.push_back(child);
  }
  return out;
}

bool PollUntil(const std::function<bool()>& done, double timeout) {
  for (const double end = MonotonicSeconds() + timeout; MonotonicSeconds() < end; Sleep(0.05)) {
    if (done()) return true;
  }
  return done();
}

TEST(LaunchOutput, TheDefaultDeploymentRefusesForgedCommandsAndSurvivesADeadPipeAndCtrlC) {
  TempDir dir;
  const std::string url = UniqueLcmUrl();
  const std::string logs = dir.File("logs");
  TestNode test(url);
  Collector<robot_state_t> states(test.node, "ROBOT_STATE");
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  // As a user types it: the shipped deployment, its output through tee.
  const std::string status_file = dir.File("launcher.status");
  const std::string cmd = "'" + BinaryPath("femservo") + "' launch '" + std::string(FEMSERVO_SOURCE_DIR) +
                          "/deploy/sim-one-host.yaml' --lcm-url '" + url + "' --log-dir '" + logs +
                          "' 2>&1 | tee '" + dir.File("tee.txt") + "'; echo \"${PIPESTATUS[0]}\" > '" + status_file +
                          "'";
  TestProcess shell({"/bin/bash", "-c", cmd}, {"OMP_WAIT_POLICY=PASSIVE", "OPENBLAS_NUM_THREADS=1"});
  std::string session;
  ASSERT_TRUE(PollUntil([&] { return !(session = SessionFolder(logs)).empty(); }, 30.0)) << shell.output();
  const std::string launch_log = session + "/launch.log";
  ASSERT_TRUE(PollUntil([&] { return Read(launch_log).find("process(es) running") != std::string::npos; }, 150.0))
      << Read(launch_log);
  // No key_file in the shipped deployment: the host key, made outside the checkout.
  EXPECT_NE(Read(launch_log).find("commands signed with /"), std::string::npos) << Read(launch_log);
  EXPECT_NE(Read(launch_log).find("/femservo/command.key"), std::string::npos) << Read(launch_log);

  // 1,000 GRIPPER_CMDs of the armed session (auto_arm in simulation), in
  // order and fresh: unsigned, random mac bytes, another key's mac.
  ASSERT_TRUE(states.WaitForCount(10, 10.0));
  const robot_state_t armed = states.messages().back();
  ASSERT_GT(armed.session, 0);
  const std::optional<heartbeat_t> before = WaitForHeartbeat(heartbeats, "robot_bridge", 10.0);
  ASSERT_TRUE(before);
  const size_t from = states.size();
  const CommandKey other = CommandKey::Generate();
  std::mt19937 rng(7);
  int sent = 0;
  for (int i = 0; i < 334 && sent < 1000; ++i) {
    for (int kind = 0; kind < 3 && sent < 1000; ++kind) {
      gripper_cmd_t c = MotionCmd(armed.session, armed.last_cmd_seq + 1000 + sent);
      if (kind == 1) {
        c.mac_size = 32;
        c.mac.resize(32);
        for (uint8_t& b : c.mac) b = static_cast<uint8_t>(rng());
      }
      if (kind == 2) SignMessage(other, &c);
      test.node.Publish("GRIPPER_CMD", c);
      ++sent;
    }
    Sleep(0.003);
  }
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "robot_bridge", 10.0, [&](const heartbeat_t& h) {
    return h.rejected >= before->rejected + sent;
  })) << Read(launch_log);
  const std::optional<heartbeat_t> after = WaitForHeartbeat(heartbeats, "robot_bridge", 10.0);
  EXPECT_EQ(after->rejected - before->rejected, sent);
  std::printf("default one-host deployment: %lld of %d forged GRIPPER_CMDs rejected\n",
              static_cast<long long>(after->rejected - before->rejected), sent);
  const std::vector<robot_state_t> during = states.messages();
  for (size_t i = from; i < during.size(); ++i) {
    ASSERT_NE(during[i].mode, robot_state_t::MODE_RUNNING) << "a forged command moved the robot";
    ASSERT_EQ(MaxDqCmd(during[i]), 0.0);
  }

  // The reader of the pipe dies; the launcher goes on writing its table into it.
  const std::vector<int> tee = ChildrenNamed(shell.pid(), "tee");
  const std::vector<int> launcher = ChildrenNamed(shell.pid(), "femservo");
  ASSERT_EQ(tee.size(), 1u);
  ASSERT_EQ(launcher.size(), 1u);
  ASSERT_EQ(kill(tee[0], SIGKILL), 0);
  Sleep(3.0);
  for (const char* name : {"robot_bridge", "controller", "fem_server"}) {
    EXPECT_TRUE(WaitForHeartbeat(heartbeats, name, 5.0, [&](const heartbeat_t& h) {
      return h.state != heartbeat_t::STATE_STOPPING && h.header.utime > WallUtime() - 1'000'000;
    })) << name << " is gone after the pipe's reader died\n" << Read(launch_log);
  }
  // Ctrl-C: the robot to rest first, then every child, each exiting 0.
  ASSERT_EQ(kill(launcher[0], SIGINT), 0);
  ASSERT_TRUE(PollUntil([&] { return !Read(status_file).empty(); }, 60.0)) << Read(launch_log);
  EXPECT_EQ(Read(status_file), "0\n") << Read(launch_log);
  const std::string record = Read(launch_log);
  EXPECT_NE(record.find("launch: robot at rest"), std::string::npos) << record;
  for (const char* name :
       {"robot_bridge", "sim_world", "camera_capture", "segmenter", "marker_tracker", "fem_server", "controller"}) {
    EXPECT_NE(record.find(std::string("launch: ") + name + " stopped (exit 0)"), std::string::npos) << name << "\n"
                                                                                                     << record;
  }
  EXPECT_NE(record.find("launch: all stopped"), std::string::npos) << record;
  EXPECT_TRUE(std::filesystem::exists(session + "/robot_bridge.log"));
  EXPECT_NE(Read(session + "/robot_bridge.log").find("commands authenticated with"), std::string::npos);
  shell.Wait(10.0);
}

std::string WriteTwoProcessDeployment(const TempDir& dir, const std::string& bridge_yaml, const std::string& url) {
  {
    std::ofstream b(dir.File("bridge.yaml"));
    b << bridge_yaml;
  }
  const std::string path = dir.File("deploy.yaml");
  std::ofstream d(path);
  d << "name: small\n";
  if (!url.empty()) d << "lcm_url: \"" << url << "\"\n";
  d << "processes:\n"
    << "  - {name: robot_bridge, binary: femservo_robot_bridge, config: bridge.yaml}\n"
    << "  - {name: controller, binary: femservo_controller}\n";
  return path;
}

TEST(LaunchOutput, AChildWithABadConfigFailsTheLaunchAtOnceWithItsOwnError) {
  TempDir dir;
  const std::string deploy = WriteTwoProcessDeployment(dir, "state_rate: fast\n", UniqueLcmUrl());
  const double t0 = MonotonicSeconds();
  TestProcess launch({BinaryPath("femservo"), "launch", deploy, "--quiet", "--log-dir", dir.File("logs")});
  const int rc = launch.Wait(60.0);
  const double took = MonotonicSeconds() - t0;
  EXPECT_EQ(rc, 1) << launch.output();
  EXPECT_NE(launch.output().find("process robot_bridge exited with code 2 during start-up"), std::string::npos)
      << launch.output();
  EXPECT_NE(launch.output().find("key 'state_rate': expected a number, got 'fast'"), std::string::npos)
      << launch.output();
  EXPECT_EQ(launch.output().find("not confirmed at rest"), std::string::npos) << launch.output();
  // 20 s before (its start timeout); the launcher's own LCM start-up is in this figure.
  EXPECT_LT(took, 10.0) << "wide margin for a loaded host";
  std::printf("launch with a broken child config failed in %.2f s\n", took);
}

TEST(LaunchOutput, TakesItsUrlFromTheCommandLineOrTheEnvironment) {
  for (const bool from_env : {false, true}) {
    SCOPED_TRACE(from_env ? "$LCM_DEFAULT_URL" : "--lcm-url");
    TempDir dir;
    const std::string url = UniqueLcmUrl();
    TestNode test(url);
    Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
    test.node.Start();
    const std::string deploy = WriteTwoProcessDeployment(dir, "state_rate: 100\n", "");
    std::vector<std::string> argv = {BinaryPath("femservo"), "launch", deploy, "--quiet", "--log-dir",
                                     dir.File("logs"), "--duration", "3"};
    if (!from_env) argv.insert(argv.end(), {"--lcm-url", url});
    TestProcess launch(argv, from_env ? std::vector<std::string>{"LCM_DEFAULT_URL=" + url} : std::vector<std::string>{});
    EXPECT_TRUE(WaitForHeartbeat(heartbeats, "controller", 60.0)) << launch.output();
    EXPECT_EQ(launch.Wait(60.0), 0) << launch.output();
    EXPECT_NE(launch.output().find("launch: LCM URL " + url), std::string::npos) << launch.output();
  }
}

TEST(LaunchOutput, UnauthenticatedIsAnExplicitLoudChoiceForOneHostOnly) {
  TempDir dir;
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  Collector<robot_state_t> states(test.node, "ROBOT_STATE");
  test.node.Start();
  {
    std::ofstream b(dir.File("bridge.yaml"));
    b << "state_rate: 100\n";
    std::ofstream d(dir.File("open.yaml"));
    d << "name: open\nlcm_url: \"" << url << "\"\nunauthenticated: true\nprocesses:\n"
      << "  - {name: robot_bridge, binary: femservo_robot_bridge, config: bridge.yaml}\n";
  }
  TestProcess launch({BinaryPath("femservo"), "launch", dir.File("open.yaml"), "--quiet", "--log-dir", dir.File("logs"),
                      "--duration", "4"});
  const std::optional<heartbeat_t> h = WaitForHeartbeat(heartbeats, "robot_bridge", 60.0, [](const heartbeat_t& m) {
    return m.state == heartbeat_t::STATE_RUNNING;
  });
  ASSERT_TRUE(h) << launch.output();
  EXPECT_NE(h->detail.find("UNAUTHENTICATED"), std::string::npos) << h->detail;
  // An unsigned ARM (no key anywhere) is taken.
  ASSERT_TRUE(states.WaitForCount(1, 10.0));
  bridge_cmd_t arm{};
  arm.header.utime = WallUtime();
  arm.command = bridge_cmd_t::ARM;
  arm.controller = "controller";
  arm.nonce = states.messages().back().arm_nonce;
  test.node.Publish("BRIDGE_CMD", arm);
  EXPECT_TRUE(states.WaitFor([](const std::vector<robot_state_t>& all) {
    return !all.empty() && all.back().mode == robot_state_t::MODE_ARMED;
  }, 10.0)) << launch.output();
  EXPECT_EQ(launch.Wait(60.0), 0) << launch.output();
  EXPECT_NE(launch.output().find("launch: UNAUTHENTICATED"), std::string::npos) << launch.output();
  EXPECT_NE(launch.output().find("[robot_bridge]"), std::string::npos) << launch.output();
  EXPECT_NE(launch.output().find("UNAUTHENTICATED: commands are not checked"), std::string::npos) << launch.output();

  // Across hosts it is refused outright.
  {
    std::ofstream d(dir.File("open_lab.yaml"));
    d << "name: open-lab\nlcm_url: \"udpm://239.255.76.67:7667?ttl=1\"\nunauthenticated: true\nprocesses:\n"
      << "  - {name: robot_bridge, binary: femservo_robot_bridge, host: robot-pc}\n"
      << "  - {name: controller, binary: femservo_controller, host: robot-pc}\n"
      << "  - {name: fem_server, binary: femservo_fem_server, host: fem-pc}\n";
  }
  TestProcess lab({BinaryPath("femservo"), "launch", dir.File("open_lab.yaml"), "--host", "robot-pc", "--quiet"});
  EXPECT_EQ(lab.Wait(30.0), 1) << lab.output();
  EXPECT_NE(lab.output().find("key 'unauthenticated': a deployment across hosts must authenticate its commands"),
            std::string::npos)
      << lab.output();
  // And so is a URL that leaves this host, even on one host, even from the command line.
  TestProcess wide({BinaryPath("femservo"), "launch", dir.File("open.yaml"), "--quiet", "--lcm-url",
                    "udpm://239.255.76.67:7667?ttl=1"});
  EXPECT_EQ(wide.Wait(30.0), 1) << wide.output();
  EXPECT_NE(wide.output().find("key 'unauthenticated': needs an LCM URL with ttl=0"), std::string::npos)
      << wide.output();
}

}  // namespace
}  // namespace femservo::testing

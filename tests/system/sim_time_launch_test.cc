// femservo launch --time-factor: the SIM_CLOCK source starts first, every
// process gets --sim-clock, everything stops; nonsense and real hardware are
// refused with a message that says why.
#include <csignal>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/control_status_t.hpp"
#include "femservo/sim_clock_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

std::string WriteDeployment(const TempDir& dir, const std::string& url, const std::string& bridge_backend = "") {
  const std::string path = dir.File("deploy.yaml");
  std::ofstream d(path);
  d << "name: test\nlcm_url: \"" << url << "\"\n"
    << "processes:\n"
    << "  - {name: controller, binary: femservo_controller}\n";
  if (!bridge_backend.empty()) {
    std::ofstream(dir.File("robot_bridge.yaml")) << "backend: " << bridge_backend << "\n";
    d << "  - {name: robot_bridge, binary: femservo_robot_bridge, config: robot_bridge.yaml}\n";
  }
  return path;
}

TEST(SimTimeLaunch, StartsTheClockFirstAndRunsProcessesOnIt) {
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  Collector<control_status_t> status(test.node, "CONTROL_STATUS");
  Collector<sim_clock_t> clock(test.node, "SIM_CLOCK");
  test.node.Start();
  TestProcess launch({BinaryPath("femservo"), "launch", WriteDeployment(dir, url), "--quiet", "--time-factor", "0.5"});
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "controller", 30.0)) << launch.output();
  ASSERT_TRUE(status.WaitForCount(20, 20.0)) << launch.output();
  // The clock's first heartbeat came before the controller's.
  const std::vector<heartbeat_t> all = heartbeats.messages();
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.front().name, "sim_clock");
  const std::vector<sim_clock_t> ticks = clock.messages();
  ASSERT_FALSE(ticks.empty());
  EXPECT_DOUBLE_EQ(ticks.back().time_factor, 0.5);
  // 1 ms of simulated time per message (a multiple of it where UDP lost one).
  for (size_t i = 1; i < ticks.size(); ++i) {
    const int64_t step = ticks[i].header.utime - ticks[i - 1].header.utime;
    ASSERT_TRUE(step > 0 && step % 1000 == 0) << step;
  }
  // The controller's stamps are simulated time, within a tick of SIM_CLOCK.
  const control_status_t s = status.messages().back();
  EXPECT_LE(s.header.utime, clock.messages().back().header.utime + 1000);
  EXPECT_GE(s.header.utime, ticks.front().header.utime);
  launch.Signal(SIGINT);
  EXPECT_EQ(launch.Wait(20.0), 0) << launch.output();
  EXPECT_NE(launch.output().find("simulated time at 0.5 of real time"), std::string::npos) << launch.output();
}

int Refused(const std::vector<std::string>& argv, std::string* output) {
  TestProcess p(argv);
  const int rc = p.Wait(20.0);
  *output = p.output();
  return rc;
}

TEST(SimTimeLaunch, RefusesFactorsOutsideZeroOneAndRealHardware) {
  TempDir dir;
  const std::string url = UniqueLcmUrl();
  std::string out;
  for (const char* f : {"0", "-0.5", "1.5"}) {
    EXPECT_EQ(Refused({BinaryPath("femservo"), "launch", WriteDeployment(dir, url), "--time-factor", f}, &out), 2) << out;
    EXPECT_NE(out.find("outside (0, 1]"), std::string::npos) << out;
  }
  EXPECT_EQ(Refused({BinaryPath("femservo"), "launch", WriteDeployment(dir, url, "franka"), "--time-factor", "0.5"},
                    &out),
            2)
      << out;
  EXPECT_NE(out.find("robot_bridge has backend 'franka'"), std::string::npos) << out;
  EXPECT_NE(out.find("cannot follow simulated time"), std::string::npos) << out;
  // One SIM_CLOCK for the whole system: not split over launchers on several hosts.
  EXPECT_EQ(Refused({BinaryPath("femservo"), "launch", std::string(FEMSERVO_SOURCE_DIR) + "/deploy/sim-two-hosts.yaml",
                     "--host", "robot-host", "--time-factor", "0.5"},
                    &out),
            2)
      << out;
  EXPECT_NE(out.find("runs on host fem-host"), std::string::npos) << out;
  // The clock source alone refuses a bad factor too.
  EXPECT_EQ(Refused({BinaryPath("femservo"), "simclock", "--lcm-url", url, "--time-factor", "2"}, &out), 2) << out;
}

// A real robot cannot follow simulated time: robot_bridge refuses it at start.
TEST(SimTimeLaunch, BridgeRefusesARealRobotOnSimClock) {
  TempDir dir;
  std::ofstream(dir.File("robot_bridge.yaml")) << "backend: franka\n";
  std::string out;
  const int rc = Refused({BinaryPath("femservo_robot_bridge"), "--config", dir.File("robot_bridge.yaml"), "--lcm-url",
                          UniqueLcmUrl(), "--sim-clock"},
                         &out);
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find("backend"), std::string::npos) << out;
}

}  // namespace
}  // namespace femservo::testing

// A process run with --sim-clock takes its time from SIM_CLOCK: its loop runs
// per simulated second, stamps in simulated time, and stops when time stops.
#include <thread>

#include <gtest/gtest.h>

#include "femservo/gripper_cmd_t.hpp"
#include "femservo/sim_clock_t.hpp"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

TEST(SimClock, ProcessLoopFollowsSimulatedTime) {
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<gripper_cmd_t> cmds(test.node, "GRIPPER_CMD");
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestProcess controller({BinaryPath("femservo_controller"), "--lcm-url", url, "--sim-clock"});
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "controller", 20.0)) << controller.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_TRUE(cmds.messages().empty()) << "the loop ran before any SIM_CLOCK";

  // One simulated second from t = 1000 s, in 5 ms steps, 2.5x faster than real time.
  const int64_t t0 = 1'000'000'000;
  sim_clock_t clock{};
  clock.time_factor = 2.5;
  for (int k = 0; k <= 200; ++k) {
    clock.header.utime = t0 + k * 5000;
    clock.header.seq = k;
    test.node.Publish("SIM_CLOCK", clock);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::vector<gripper_cmd_t> got = cmds.messages();
  // 60 Hz for 1 s of simulated time; a stalled wake-up on this host may skip
  // a tick (counted as an overrun), never add one.
  EXPECT_LE(got.size(), 61u);
  EXPECT_GE(got.size(), 40u);
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_GE(got[i].header.utime, t0);
    EXPECT_LE(got[i].header.utime, t0 + 1'000'000);
    // Deadlines are 16.7 ms apart in simulated time from the first SIM_CLOCK
    // time, and each tick is stamped at or after its own deadline: the i-th
    // cannot come before i periods. (Two stamps can be closer than a period:
    // a tick woken late, then one on time. That spacing check failed 3 of 25
    // runs beside the reliability tests; this is the loop's real invariant.)
    EXPECT_GE(got[i].header.utime, t0 + static_cast<int64_t>(i) * 16667) << i;
    if (i > 0) {
      EXPECT_GE(got[i].header.utime, got[i - 1].header.utime) << i;
    }
  }
  // Time stands still: so does the loop.
  cmds.Clear();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_TRUE(cmds.messages().empty());
  EXPECT_EQ(controller.Stop(), 0);
}

}  // namespace
}  // namespace femservo::testing

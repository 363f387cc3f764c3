// SIGTERM stops a process within 100 ms; a bad config fails at start with the key named.
#include <algorithm>
#include <csignal>
#include <fstream>

#include <gtest/gtest.h>

#include "procs/runtime/clock.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

std::string RelayConfig(const TempDir& dir, const std::string& extra) {
  const std::string path = dir.File("relay.yaml");
  std::ofstream cfg(path);
  cfg << "channels: [ROBOT_STATE]\noutput_url: \"" << UniqueLcmUrl() << "\"\n" << extra;
  return path;
}

TEST(Lifecycle, SigtermStopsWithin100ms) {
  TempDir dir;
  const std::string config = RelayConfig(dir, "");
  std::vector<double> stop_times;
  for (int trial = 0; trial < 5; ++trial) {
    const std::string url = UniqueLcmUrl();
    TestNode test(url);
    Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
    test.node.Start();
    TestProcess relay({BinaryPath("femservo_relay"), "--config", config, "--lcm-url", url});
    ASSERT_TRUE(WaitForHeartbeat(heartbeats, "relay", 20.0,
                                 [](const heartbeat_t& h) { return h.state == heartbeat_t::STATE_RUNNING; }))
        << relay.output();
    const double t0 = MonotonicSeconds();
    relay.Signal(SIGTERM);
    ASSERT_EQ(relay.Wait(10.0), 0) << relay.output();
    stop_times.push_back(MonotonicSeconds() - t0);
    // It said goodbye: the last heartbeat is STOPPING.
    EXPECT_TRUE(WaitForHeartbeat(heartbeats, "relay", 5.0,
                                 [](const heartbeat_t& h) { return h.state == heartbeat_t::STATE_STOPPING; }));
  }
  std::sort(stop_times.begin(), stop_times.end());
  // This host is not real-time (stalls of ~100 ms happen): the median of five
  // must be within 100 ms, and no stop may take more than 2 s.
  EXPECT_LT(stop_times[2], 0.100) << "median stop " << stop_times[2] << " s";
  EXPECT_LT(stop_times.back(), 2.0);
  std::printf("stop after SIGTERM: min %.1f ms, median %.1f ms, max %.1f ms\n", 1e3 * stop_times.front(),
              1e3 * stop_times[2], 1e3 * stop_times.back());
}

TEST(Lifecycle, BadConfigFailsAtStartNamingTheKey) {
  TempDir dir;
  struct Case {
    std::string extra;
    std::string expect;
  };
  for (const Case& c : {Case{"drop_probabilty: 0.1\n", "'drop_probabilty': unknown key"},
                        Case{"drop_probability: 2\n", "'drop_probability': value 2 is outside [0, 1]"},
                        Case{"delay: soon\n", "'delay': expected a number, got 'soon'"},
                        Case{"seed: [1\n", "YAML syntax error at line"}}) {
    const std::string config = RelayConfig(dir, c.extra);
    TestProcess relay({BinaryPath("femservo_relay"), "--config", config, "--lcm-url", UniqueLcmUrl()});
    EXPECT_EQ(relay.Wait(20.0), 2) << relay.output();
    EXPECT_NE(relay.output().find(c.expect), std::string::npos) << relay.output();
    EXPECT_NE(relay.output().find(config), std::string::npos) << "the file is named";
  }
  TestProcess missing({BinaryPath("femservo_relay"), "--config", dir.File("nope.yaml")});
  EXPECT_EQ(missing.Wait(20.0), 2);
  EXPECT_NE(missing.output().find("cannot open the file"), std::string::npos) << missing.output();
}

}  // namespace
}  // namespace femservo::testing

// femservo launch: start in order, restart a crashed process, stop cleanly; systemd units.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "procs/runtime/clock.h"

#include <gtest/gtest.h>

#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

std::string WriteDeployment(const TempDir& dir, const std::string& url, const std::string& extra_process = "") {
  {
    std::ofstream relay(dir.File("relay.yaml"));
    relay << "channels: [ROBOT_STATE]\noutput_url: \"" << UniqueLcmUrl() << "\"\n";
  }
  const std::string path = dir.File("deploy.yaml");
  std::ofstream d(path);
  d << "name: test\nlcm_url: \"" << url << "\"\n"
    << "restart: {max_restarts: 3, backoff_initial: 0.2, backoff_max: 1}\n"
    << "processes:\n"
    << "  - {name: relay_a, binary: femservo_relay, config: relay.yaml}\n"
    << "  - {name: controller, binary: femservo_controller}\n"
    << extra_process;
  return path;
}

TEST(Launch, StartsInOrderRestartsACrashAndStopsEverything) {
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  const std::string deploy = WriteDeployment(dir, url);
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestProcess launch({BinaryPath("femservo"), "launch", deploy, "--quiet"});
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "relay_a", 30.0)) << launch.output();
  const std::optional<heartbeat_t> ctrl = WaitForHeartbeat(
      heartbeats, "controller", 30.0, [](const heartbeat_t& h) { return h.state == heartbeat_t::STATE_RUNNING; });
  ASSERT_TRUE(ctrl) << launch.output();
  // Order: the controller started after the relay was running.
  const std::vector<heartbeat_t> all = heartbeats.messages();
  size_t first_relay = all.size(), first_ctrl = all.size();
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i].name == "relay_a" && first_relay == all.size()) first_relay = i;
    if (all[i].name == "controller" && first_ctrl == all.size()) first_ctrl = i;
  }
  EXPECT_LT(first_relay, first_ctrl);

  // kill -9 the controller once the launcher has started everything: it restarts it (new pid).
  const double t0 = MonotonicSeconds();
  while (launch.output().find("process(es) running") == std::string::npos && MonotonicSeconds() - t0 < 30.0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(kill(ctrl->pid, SIGKILL), 0);
  const std::optional<heartbeat_t> again = WaitForHeartbeat(heartbeats, "controller", 30.0, [&](const heartbeat_t& h) {
    return h.pid != ctrl->pid && h.state == heartbeat_t::STATE_RUNNING;
  });
  ASSERT_TRUE(again) << launch.output();
  EXPECT_NE(launch.output().find("controller crashed (signal 9); restart 1"), std::string::npos) << launch.output();

  // Ctrl-C: everything stops, the launcher exits 0.
  launch.Signal(SIGINT);
  EXPECT_EQ(launch.Wait(30.0), 0) << launch.output();
  EXPECT_NE(launch.output().find("launch: all stopped"), std::string::npos);
  EXPECT_EQ(kill(again->pid, 0), -1) << "the controller outlived the launcher";
}

TEST(Launch, MissingBinaryOrBadDeploymentFailsClearly) {
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  const std::string deploy =
      WriteDeployment(dir, url, "  - {name: ghost, binary: femservo_no_such_process}\n");
  TestProcess launch({BinaryPath("femservo"), "launch", deploy});
  EXPECT_EQ(launch.Wait(30.0), 1);
  EXPECT_NE(launch.output().find("femservo_no_such_process not found"), std::string::npos) << launch.output();

  std::ofstream bad(dir.File("bad.yaml"));
  bad << "name: x\nprocesses:\n  - {name: a, binary: femservo_relay, host: h1}\n  - {name: a, binary: femservo_relay, host: h2}\n";
  bad.close();
  TestProcess check({BinaryPath("femservo"), "launch", dir.File("bad.yaml")});
  EXPECT_EQ(check.Wait(30.0), 1);
  EXPECT_NE(check.output().find("'a' is used twice"), std::string::npos) << check.output();
}

TEST(Launch, EmitsSystemdUnitsPerHost) {
  TempDir dir;
  {
    std::ofstream key(dir.File("key"));
    key << "k";
  }
  std::ofstream d(dir.File("two.yaml"));
  d << "name: lab\nlcm_url: \"udpm://239.255.76.67:7667?ttl=1\"\nkey_file: key\nprocesses:\n"
    << "  - {name: fem_server, binary: femservo_fem_server, host: fem-pc}\n"
    << "  - {name: controller, binary: femservo_controller, host: robot-pc}\n"
    << "  - {name: robot_bridge, binary: femservo_robot_bridge, host: robot-pc}\n";
  d.close();
  TestProcess emit({BinaryPath("femservo"), "launch", dir.File("two.yaml"), "--emit-systemd", dir.File("units")});
  ASSERT_EQ(emit.Wait(30.0), 0) << emit.output();
  EXPECT_TRUE(std::filesystem::exists(dir.File("units/fem-pc/femservo-fem_server.service")));
  EXPECT_TRUE(std::filesystem::exists(dir.File("units/robot-pc/femservo-lab.target")));
  std::ifstream unit(dir.File("units/robot-pc/femservo-robot_bridge.service"));
  const std::string text((std::istreambuf_iterator<char>(unit)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("After=femservo-controller.service"), std::string::npos) << text;
  EXPECT_NE(text.find("--lcm-url \"udpm://239.255.76.67:7667?ttl=1\""), std::string::npos) << text;
  EXPECT_NE(text.find("Type=notify"), std::string::npos) << text;
  EXPECT_NE(text.find("WatchdogSec="), std::string::npos) << text;
  EXPECT_NE(text.find("LimitRTPRIO=95"), std::string::npos) << text;

  std::ofstream ttl0(dir.File("ttl0.yaml"));
  ttl0 << "name: lab\nkey_file: key\nprocesses:\n  - {name: a, binary: femservo_relay, host: h1}\n"
       << "  - {name: b, binary: femservo_relay, host: h2}\n";
  ttl0.close();
  TestProcess refuse({BinaryPath("femservo"), "launch", dir.File("ttl0.yaml"), "--emit-systemd", dir.File("u2")});
  EXPECT_EQ(refuse.Wait(30.0), 1);
  EXPECT_NE(refuse.output().find("need ttl >= 1"), std::string::npos) << refuse.output();
}

}  // namespace
}  // namespace femservo::testing

namespace femservo::testing {
namespace {

// The configs and deployments shipped in config/ and deploy/ load and start.
TEST(ShippedFiles, ConfigsStartAndDeploymentsValidate) {
  const std::string root = FEMSERVO_SOURCE_DIR;
  for (const std::string& proc : {std::string("robot_bridge"), std::string("controller")}) {
    const std::string url = UniqueLcmUrl();
    TestNode test(url);
    Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
    test.node.Start();
    TestProcess p({BinaryPath("femservo_" + proc), "--config", root + "/config/" + proc + ".yaml", "--lcm-url", url});
    EXPECT_TRUE(WaitForHeartbeat(heartbeats, proc, 20.0, [](const heartbeat_t& h) {
      return h.state == heartbeat_t::STATE_RUNNING;
    })) << p.output();
    EXPECT_EQ(p.Stop(), 0) << p.output();
  }
  TempDir dir;
  for (const std::string& d : {std::string("sim-one-host"), std::string("lab-two-hosts")}) {
    TestProcess emit({BinaryPath("femservo"), "launch", root + "/deploy/" + d + ".yaml", "--emit-systemd", dir.path()});
    EXPECT_EQ(emit.Wait(30.0), 0) << emit.output();
  }
}

}  // namespace
}  // namespace femservo::testing

// femservo status and spy, through the binary.
#include <fstream>

#include <gtest/gtest.h>

#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

TEST(Tool, StatusListsProcessesAndExpectFailsForMissingOnes) {
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  {
    std::ofstream cfg(dir.File("relay.yaml"));
    cfg << "channels: [ROBOT_STATE]\noutput_url: \"" << UniqueLcmUrl() << "\"\n";
  }
  TestProcess relay({BinaryPath("femservo_relay"), "--config", dir.File("relay.yaml"), "--lcm-url", url,
                     "--name", "relay_a"});
  TestProcess ok({BinaryPath("femservo"), "status", "--lcm-url", url, "--duration", "3", "--expect", "relay_a"});
  EXPECT_EQ(ok.Wait(30.0), 0) << ok.output();
  EXPECT_NE(ok.output().find("relay_a"), std::string::npos) << ok.output();
  EXPECT_NE(ok.output().find("running"), std::string::npos) << ok.output();

  TestProcess missing({BinaryPath("femservo"), "status", "--lcm-url", url, "--duration", "1.5", "--expect",
                       "relay_a,controller"});
  EXPECT_EQ(missing.Wait(30.0), 1) << missing.output();
  EXPECT_NE(missing.output().find("missing, stale, stopped or faulted: controller"), std::string::npos)
      << missing.output();
}

TEST(Tool, SpyFindsOurTypes) {
  TestProcess spy({BinaryPath("femservo"), "spy", "--list-types"});
  const int rc = spy.Wait(60.0);
  if (rc == 2 && spy.output().find("not built") != std::string::npos) GTEST_SKIP() << "no JDK: " << spy.output();
  ASSERT_EQ(rc, 0) << spy.output();
  for (const char* type : {"femservo.gripper_cmd_t", "femservo.robot_state_t", "femservo.deformation_model_t",
                           "femservo.rgbd_frame_t", "femservo.heartbeat_t"}) {
    EXPECT_NE(spy.output().find(type), std::string::npos) << type;
  }
}

}  // namespace
}  // namespace femservo::testing

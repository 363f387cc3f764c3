// femservo status --latency on a log: channel rates and the camera frame ->
// GRIPPER_CMD latency computed from the commands' stamps; malformed
// commands are left out, not decoded blindly.
#include <lcm/lcm-cpp.hpp>

#include <gtest/gtest.h>

#include "femservo/gripper_cmd_t.hpp"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

TEST(Tool, LatencyFromALog) {
  TempDir dir;
  const std::string path = dir.File("session.lcmlog");
  {
    lcm::LogFile log(path, "w");
    ASSERT_TRUE(log.good());
    const int64_t t0 = 1'800'000'000'000'000;
    for (int k = 0; k < 100; ++k) {
      gripper_cmd_t c{};
      c.header = {t0 + k * 10000, k, "C"};
      c.source_utime = c.header.utime - (k < 50 ? 40000 : 60000);  // 40 ms, then 60 ms after the frame
      c.session = 1;
      c.mac_size = 0;
      std::vector<uint8_t> buf(static_cast<size_t>(c.getEncodedSize()));
      c.encode(buf.data(), 0, static_cast<int>(buf.size()));
      lcm::LogEvent e{};
      e.eventnum = k;
      e.timestamp = c.header.utime + 500;
      e.channel = "GRIPPER_CMD";
      e.datalen = static_cast<int32_t>(buf.size());
      e.data = buf.data();
      log.writeEvent(&e);
    }
    const char junk[] = "not a gripper command";
    lcm::LogEvent bad{};
    bad.eventnum = 100;
    bad.timestamp = t0 + 1'000'000;
    bad.channel = "GRIPPER_CMD";
    bad.datalen = sizeof(junk);
    bad.data = const_cast<char*>(junk);
    log.writeEvent(&bad);
  }
  TestProcess status({BinaryPath("femservo"), "status", "--latency", "--log", path});
  ASSERT_EQ(status.Wait(20.0), 0) << status.output();
  const std::string out = status.output();
  EXPECT_NE(out.find("GRIPPER_CMD"), std::string::npos) << out;
  EXPECT_NE(out.find("median 60.0 ms"), std::string::npos) << out;  // nearest-rank median of 50 x 40 and 50 x 60
  EXPECT_NE(out.find("over 100 commands (malformed ones left out)"), std::string::npos) << out;
  EXPECT_NE(out.find("101"), std::string::npos) << out;  // the channel's message count includes the bad one
}

}  // namespace
}  // namespace femservo::testing

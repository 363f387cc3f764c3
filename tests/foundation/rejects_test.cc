// Garbage, truncated, hostile-length and wrong-fingerprint messages on a typed
// channel are counted in the process's HEARTBEAT; the process keeps running
// and still forwards the valid ones.
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "femservo/gripper_cmd_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

TEST(Rejects, BadMessagesAreCountedAndTheProcessGoesOn) {
  const std::string url = UniqueLcmUrl();
  const std::string out_url = UniqueLcmUrl();
  TempDir dir;
  {
    std::ofstream cfg(dir.File("relay.yaml"));
    cfg << "channels: [ROBOT_STATE]\noutput_url: \"" << out_url << "\"\n";
  }
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestNode downstream(out_url);
  Collector<robot_state_t> forwarded(downstream.node, "ROBOT_STATE");
  downstream.node.Start();

  TestProcess relay({BinaryPath("femservo_relay"), "--config", dir.File("relay.yaml"), "--lcm-url", url});
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "relay", 20.0, [](const heartbeat_t& h) {
    return h.state == heartbeat_t::STATE_RUNNING;
  })) << relay.output();

  robot_state_t good{};
  good.header.frame = "B";
  good.last_cmd_seq = -1;
  std::vector<uint8_t> buf(good.getEncodedSize());
  good.encode(buf.data(), 0, static_cast<int>(buf.size()));

  std::vector<std::vector<uint8_t>> bad;
  bad.push_back({1, 2, 3});                                              // garbage, shorter than a hash
  bad.push_back(std::vector<uint8_t>(buf.begin(), buf.begin() + 100));  // truncated
  std::vector<uint8_t> longer = buf;
  longer.push_back(0);
  bad.push_back(longer);                                                 // trailing byte
  gripper_cmd_t other{};
  other.mac_size = 0;
  std::vector<uint8_t> other_buf(other.getEncodedSize());
  other.encode(other_buf.data(), 0, static_cast<int>(other_buf.size()));
  bad.push_back(other_buf);                                              // wrong fingerprint
  robot_state_t nan = good;
  nan.q[3] = std::numeric_limits<double>::quiet_NaN();
  std::vector<uint8_t> nan_buf(nan.getEncodedSize());
  nan.encode(nan_buf.data(), 0, static_cast<int>(nan_buf.size()));
  bad.push_back(nan_buf);                                                // NaN
  std::vector<uint8_t> hostile = buf;
  // header.frame "B": its string length field follows the hash, utime and seq.
  hostile[8 + 16] = 0x7f;
  bad.push_back(hostile);                                                // hostile string length

  for (int round = 0; round < 3; ++round) {
    for (const auto& b : bad) test.node.PublishRaw("ROBOT_STATE", b.data(), b.size());
    test.node.PublishRaw("ROBOT_STATE", buf.data(), buf.size());
  }
  const int64_t expected_rejects = 3 * static_cast<int64_t>(bad.size());
  const std::optional<heartbeat_t> hb = WaitForHeartbeat(heartbeats, "relay", 20.0, [&](const heartbeat_t& h) {
    return h.rejected >= expected_rejects && h.received >= 3;
  });
  ASSERT_TRUE(hb) << relay.output();
  EXPECT_EQ(hb->rejected, expected_rejects);
  EXPECT_EQ(hb->received, 3);
  EXPECT_TRUE(forwarded.WaitForCount(3, 10.0));
  EXPECT_TRUE(relay.running());
  EXPECT_NE(relay.output().find("rejected a message on ROBOT_STATE"), std::string::npos);
  EXPECT_EQ(relay.Stop(), 0);
}

}  // namespace
}  // namespace femservo::testing

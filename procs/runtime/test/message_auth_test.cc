// The mac of command messages: what it covers, and that every field is covered.
#include "procs/runtime/message_auth.h"

#include <cstring>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "femservo/bridge_cmd_t.hpp"
#include "femservo/gripper_cmd_t.hpp"
#include "femservo/task_t.hpp"

namespace femservo {
namespace {

gripper_cmd_t Command() {
  gripper_cmd_t c{};
  c.header.utime = 1'700'000'000'000'000;
  c.header.seq = 12;
  c.header.frame = "C";
  c.source_seq = 11;
  c.source_utime = c.header.utime - 20'000;
  c.model_seq = 3;
  c.session = 99;
  c.twist_frame = gripper_cmd_t::FRAME_C;
  c.v[0] = 0.02;
  c.w[2] = -0.1;
  c.timeout = 0.1;
  c.mac_size = 0;
  return c;
}

std::vector<uint8_t> Encode(const gripper_cmd_t& c) {
  std::vector<uint8_t> bytes(static_cast<size_t>(c.getEncodedSize()));
  c.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

TEST(MessageAuth, MacIsHmacOfTheEncodingWithAnEmptyMacField) {
  const CommandKey key = CommandKey::Generate();
  gripper_cmd_t c = Command();
  const std::vector<uint8_t> unsigned_bytes = Encode(c);
  SignMessage(key, &c);
  ASSERT_EQ(c.mac_size, 32);
  ASSERT_EQ(c.mac.size(), 32u);
  const CommandKey::Mac expected = key.Compute(unsigned_bytes.data(), unsigned_bytes.size());
  EXPECT_EQ(std::memcmp(c.mac.data(), expected.data(), 32), 0);
  EXPECT_EQ(SignedBytes(c), unsigned_bytes);
  // On the wire: the signed bytes with mac_size 32 and the 32 mac bytes at the end.
  const std::vector<uint8_t> wire = Encode(c);
  ASSERT_EQ(wire.size(), unsigned_bytes.size() + 32);
  EXPECT_TRUE(std::equal(unsigned_bytes.begin(), unsigned_bytes.end() - 4, wire.begin()));
  EXPECT_FALSE(CheckMessageMac(key, c));
}

TEST(MessageAuth, EveryFieldIsCovered) {
  const CommandKey key = CommandKey::Generate();
  gripper_cmd_t signed_cmd = Command();
  SignMessage(key, &signed_cmd);
  const std::vector<std::function<void(gripper_cmd_t&)>> changes = {
      [](gripper_cmd_t& c) { c.header.utime += 1; },   [](gripper_cmd_t& c) { c.header.seq += 1; },
      [](gripper_cmd_t& c) { c.header.frame = "B"; },  [](gripper_cmd_t& c) { c.source_seq += 1; },
      [](gripper_cmd_t& c) { c.source_utime += 1; },   [](gripper_cmd_t& c) { c.model_seq += 1; },
      [](gripper_cmd_t& c) { c.session += 1; },        [](gripper_cmd_t& c) { c.twist_frame = 1; },
      [](gripper_cmd_t& c) { c.v[0] = 0.021; },         [](gripper_cmd_t& c) { c.v[2] = 1e-12; },
      [](gripper_cmd_t& c) { c.w[0] = -0.0; },          [](gripper_cmd_t& c) { c.stop = true; },
      [](gripper_cmd_t& c) { c.timeout = 0.2; },        [](gripper_cmd_t& c) { c.mac[7] ^= 1; },
  };
  for (size_t i = 0; i < changes.size(); ++i) {
    gripper_cmd_t c = signed_cmd;
    changes[i](c);
    EXPECT_TRUE(CheckMessageMac(key, c)) << "change " << i << " was not detected";
  }
}

TEST(MessageAuth, RefusesMissingWrongSizeAndWrongKey) {
  const CommandKey key = CommandKey::Generate();
  gripper_cmd_t c = Command();
  ASSERT_TRUE(CheckMessageMac(key, c));
  EXPECT_NE(CheckMessageMac(key, c)->find("no mac"), std::string::npos);
  SignMessage(CommandKey::Generate(), &c);
  ASSERT_TRUE(CheckMessageMac(key, c));
  EXPECT_NE(CheckMessageMac(key, c)->find("bad mac"), std::string::npos);
  SignMessage(key, &c);
  c.mac.resize(16);
  c.mac_size = 16;
  EXPECT_TRUE(CheckMessageMac(key, c));
}

TEST(MessageAuth, CoversAnArmsNonceAndTimeAndATasksTargets) {
  const CommandKey key = CommandKey::Generate();
  bridge_cmd_t arm{};
  arm.header.utime = 1'700'000'000'000'000;
  arm.command = bridge_cmd_t::ARM;
  arm.controller = "controller";
  arm.nonce = 42;
  SignMessage(key, &arm);
  EXPECT_FALSE(CheckMessageMac(key, arm));
  for (int i = 0; i < 4; ++i) {
    bridge_cmd_t c = arm;
    if (i == 0) c.nonce += 1;
    if (i == 1) c.header.utime += 1;
    if (i == 2) c.controller = "other";
    if (i == 3) c.command = bridge_cmd_t::STOP;
    EXPECT_TRUE(CheckMessageMac(key, c)) << "change " << i << " was not detected";
  }
  task_t t{};
  t.header.utime = 1'700'000'000'000'000;
  t.action = task_t::ACTION_START;
  t.n_features = 1;
  t.feature_ids = {1};
  t.n_steps = 1;
  t.n_targets = 3;
  t.targets_C = {0.0, -0.02, 0.5};
  SignMessage(key, &t);
  EXPECT_FALSE(CheckMessageMac(key, t));
  t.targets_C[1] = -0.2;
  EXPECT_TRUE(CheckMessageMac(key, t));
}

}  // namespace
}  // namespace femservo

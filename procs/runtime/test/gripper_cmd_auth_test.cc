// The mac of GRIPPER_CMD: what it covers, and that every field is covered.
#include "procs/runtime/gripper_cmd_auth.h"

#include <cstring>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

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

TEST(GripperCmdAuth, MacIsHmacOfTheEncodingWithAnEmptyMacField) {
  const CommandKey key = CommandKey::Generate();
  gripper_cmd_t c = Command();
  const std::vector<uint8_t> unsigned_bytes = Encode(c);
  SignGripperCmd(key, &c);
  ASSERT_EQ(c.mac_size, 32);
  ASSERT_EQ(c.mac.size(), 32u);
  const CommandKey::Mac expected = key.Compute(unsigned_bytes.data(), unsigned_bytes.size());
  EXPECT_EQ(std::memcmp(c.mac.data(), expected.data(), 32), 0);
  EXPECT_EQ(GripperCmdSignedBytes(c), unsigned_bytes);
  // On the wire: the signed bytes with mac_size 32 and the 32 mac bytes at the end.
  const std::vector<uint8_t> wire = Encode(c);
  ASSERT_EQ(wire.size(), unsigned_bytes.size() + 32);
  EXPECT_TRUE(std::equal(unsigned_bytes.begin(), unsigned_bytes.end() - 4, wire.begin()));
  EXPECT_FALSE(CheckGripperCmdMac(key, c));
}

TEST(GripperCmdAuth, EveryFieldIsCovered) {
  const CommandKey key = CommandKey::Generate();
  gripper_cmd_t signed_cmd = Command();
  SignGripperCmd(key, &signed_cmd);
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
    EXPECT_TRUE(CheckGripperCmdMac(key, c)) << "change " << i << " was not detected";
  }
}

TEST(GripperCmdAuth, RefusesMissingWrongSizeAndWrongKey) {
  const CommandKey key = CommandKey::Generate();
  gripper_cmd_t c = Command();
  ASSERT_TRUE(CheckGripperCmdMac(key, c));
  EXPECT_NE(CheckGripperCmdMac(key, c)->find("no mac"), std::string::npos);
  SignGripperCmd(CommandKey::Generate(), &c);
  ASSERT_TRUE(CheckGripperCmdMac(key, c));
  EXPECT_NE(CheckGripperCmdMac(key, c)->find("bad mac"), std::string::npos);
  SignGripperCmd(key, &c);
  c.mac.resize(16);
  c.mac_size = 16;
  EXPECT_TRUE(CheckGripperCmdMac(key, c));
}

}  // namespace
}  // namespace femservo

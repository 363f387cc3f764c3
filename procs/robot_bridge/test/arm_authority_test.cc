// Who may arm the robot: an ARM is taken once, signed, fresh and answering
// the bridge's current challenge; nothing else is.
#include "procs/robot_bridge/arm_authority.h"

#include <gtest/gtest.h>

#include "procs/runtime/message_auth.h"

namespace femservo {
namespace {

constexpr int64_t kNow = 1'800'000'000'000'000;

bridge_cmd_t Arm(const CommandKey& key, int64_t nonce, int64_t utime = kNow) {
  bridge_cmd_t c{};
  c.header.utime = utime;
  c.command = bridge_cmd_t::ARM;
  c.controller = "controller";
  c.nonce = nonce;
  SignMessage(key, &c);
  return c;
}

TEST(ArmAuthority, ASignedFreshArmIsTakenOnceAndRenewsTheChallenge) {
  const CommandKey key = CommandKey::Generate();
  ArmAuthority authority(key);
  const int64_t nonce = authority.nonce();
  EXPECT_GT(nonce, 0);
  const bridge_cmd_t arm = Arm(key, nonce);
  EXPECT_FALSE(authority.Check(arm, kNow + 100'000));
  EXPECT_NE(authority.nonce(), nonce);
  const std::optional<std::string> again = authority.Check(arm, kNow + 200'000);
  ASSERT_TRUE(again) << "the same ARM twice";
  EXPECT_NE(again->find("another challenge"), std::string::npos) << *again;
  EXPECT_EQ(authority.refused(), 1);
}

TEST(ArmAuthority, RefusesUnsignedForgedStaleAndOlderArms) {
  const CommandKey key = CommandKey::Generate();
  ArmAuthority authority(key);
  bridge_cmd_t unsigned_arm = Arm(key, authority.nonce());
  unsigned_arm.mac_size = 0;
  unsigned_arm.mac.clear();
  EXPECT_NE(authority.Check(unsigned_arm, kNow)->find("no mac"), std::string::npos);
  EXPECT_NE(authority.Check(Arm(CommandKey::Generate(), authority.nonce()), kNow)->find("bad mac"),
            std::string::npos);
  bridge_cmd_t random_mac = Arm(key, authority.nonce());
  for (uint8_t& b : random_mac.mac) b = static_cast<uint8_t>(b * 31 + 7);
  EXPECT_NE(authority.Check(random_mac, kNow)->find("bad mac"), std::string::npos);
  EXPECT_NE(authority.Check(Arm(key, authority.nonce(), kNow - 60'000'000), kNow)->find("dated"), std::string::npos);
  EXPECT_NE(authority.Check(Arm(key, authority.nonce(), kNow + 60'000'000), kNow)->find("dated"), std::string::npos);
  EXPECT_NE(authority.Check(Arm(key, authority.nonce() + 1), kNow)->find("another challenge"), std::string::npos);
  EXPECT_EQ(authority.refused(), 6);
  EXPECT_FALSE(authority.Check(Arm(key, authority.nonce(), kNow), kNow));
  EXPECT_NE(authority.Check(Arm(key, authority.nonce(), kNow - 1), kNow)->find("not newer"), std::string::npos);
}

TEST(ArmAuthority, WithoutAKeyEveryArmIsTaken) {
  ArmAuthority authority(std::nullopt);
  bridge_cmd_t c{};
  c.command = bridge_cmd_t::ARM;
  EXPECT_FALSE(authority.Check(c, kNow));
  EXPECT_FALSE(authority.authenticated());
}

}  // namespace
}  // namespace femservo

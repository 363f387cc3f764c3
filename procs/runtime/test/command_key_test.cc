// CommandKey: the key format and HMAC-SHA256 against a published test vector.
#include "procs/runtime/command_key.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace femservo {
namespace {

std::string Hex(const uint8_t* p, size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (size_t i = 0; i < n; ++i) {
    s += digits[p[i] >> 4];
    s += digits[p[i] & 15];
  }
  return s;
}

// RFC 4231 test case 1: key = 20 x 0x0b, data "Hi There". HMAC pads a short
// key with zeros to the block size, so the same key zero-padded to 32 bytes
// gives the same HMAC-SHA256.
TEST(CommandKey, MatchesRfc4231TestCase1) {
  std::string key_hex;
  for (int i = 0; i < 32; ++i) key_hex += i < 20 ? "0b" : "00";
  const CommandKey key = CommandKey::Parse(key_hex + "\n");
  const std::string data = "Hi There";
  const CommandKey::Mac mac = key.Compute(data.data(), data.size());
  EXPECT_EQ(Hex(mac.data(), mac.size()), "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
  EXPECT_TRUE(key.Verify(data.data(), data.size(), mac.data()));
}

TEST(CommandKey, VerifyRefusesAnyChangedBitOfDataOrMac) {
  const CommandKey key = CommandKey::Generate();
  std::string data = "GRIPPER_CMD bytes";
  CommandKey::Mac mac = key.Compute(data.data(), data.size());
  for (size_t i = 0; i < mac.size(); ++i) {
    CommandKey::Mac bad = mac;
    bad[i] ^= 0x01;
    EXPECT_FALSE(key.Verify(data.data(), data.size(), bad.data())) << "mac byte " << i;
  }
  for (size_t i = 0; i < data.size(); ++i) {
    std::string bad = data;
    bad[i] ^= 0x40;
    EXPECT_FALSE(key.Verify(bad.data(), bad.size(), mac.data())) << "data byte " << i;
  }
  const CommandKey other = CommandKey::Generate();
  EXPECT_FALSE(other.Verify(data.data(), data.size(), mac.data()));
}

TEST(CommandKey, ParsesHexWithOrWithoutNewlineAndRawBytes) {
  const std::string hex = "000102030405060708090a0b0c0d0e0f101112131415161718191A1B1C1D1E1F";
  std::string raw;
  for (int i = 0; i < 32; ++i) raw += static_cast<char>(i);
  const std::string data = "x";
  const CommandKey::Mac ref = CommandKey::Parse(raw).Compute(data.data(), 1);
  for (const std::string& text : {hex, hex + "\n", hex + "\r\n"}) {
    EXPECT_EQ(CommandKey::Parse(text).Compute(data.data(), 1), ref) << text;
  }
}

TEST(CommandKey, RefusesWrongSizesAndNonHex) {
  const std::string hex(64, 'a');
  for (const std::string& bad : {std::string(), std::string(31, 'x'), std::string(33, 'x'), hex.substr(0, 62),
                                 hex + "aa", hex + "\n\n", hex + " ", std::string(32, 'a'),
                                 std::string(63, 'a') + "g", "0x" + hex.substr(0, 62)}) {
    EXPECT_THROW(CommandKey::Parse(bad), std::invalid_argument) << "'" << bad << "'";
  }
}

TEST(CommandKey, ErrorsNeverEchoTheKey) {
  const std::string hex = std::string(60, 'c') + "zzzz";
  try {
    CommandKey::Parse(hex);
    FAIL() << "accepted non-hex";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).find("cccc"), std::string::npos) << e.what();
  }
}

TEST(CommandKey, GeneratedKeysDiffer) {
  const std::string data = "x";
  EXPECT_NE(CommandKey::Generate().Compute(data.data(), 1), CommandKey::Generate().Compute(data.data(), 1));
}

}  // namespace
}  // namespace femservo

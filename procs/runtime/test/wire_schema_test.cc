#include "procs/runtime/wire_schema.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "femservo/gripper_cmd_t.hpp"
#include "femservo/heartbeat_t.hpp"
#include "femservo/point_cloud_t.hpp"

namespace femservo::wire {
namespace {

template <class Msg>
std::vector<uint8_t> Encode(const Msg& m) {
  std::vector<uint8_t> buf(m.getEncodedSize());
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

point_cloud_t Cloud(int n) {
  point_cloud_t c;
  c.header.utime = 123;
  c.header.seq = 7;
  c.header.frame = "C";
  c.source_seq = 6;
  c.source_utime = 100;
  c.n = n;
  c.n3 = 3 * n;
  for (int i = 0; i < 3 * n; ++i) c.xyz.push_back(0.001f * i);
  return c;
}

TEST(WireSchema, EveryTypeIsInTheTable) {
  for (const char* name : {"header_t", "rgbd_frame_t", "point_cloud_t", "feature_points_t", "task_t",
                           "deformation_model_t", "fem_state_t", "gripper_cmd_t", "robot_state_t",
                           "control_status_t", "sim_object_truth_t", "heartbeat_t", "sim_clock_t",
                           "bridge_cmd_t"}) {
    EXPECT_NE(FindType(name), nullptr) << name;
  }
  EXPECT_EQ(FindTypeByFingerprint(static_cast<uint64_t>(heartbeat_t::getHash()))->name, "heartbeat_t");
}

TEST(WireSchema, AcceptsValidMessagesAndVisitsTheirValues) {
  const std::vector<uint8_t> buf = Encode(Cloud(5));
  const TypeSchema& type = *FindType("point_cloud_t");
  EXPECT_EQ(CheckEncoded(type, buf.data(), buf.size()), std::nullopt);
  std::vector<std::string> paths;
  int64_t seq = -1;
  double last = 0;
  WalkEncoded(type, buf.data(), buf.size(), [&](const WalkValue& v, int64_t, int64_t) {
    paths.push_back(v.path);
    if (v.path == "header.seq") seq = v.i;
    if (v.path == "xyz[14]") last = v.d;
    return true;
  });
  EXPECT_EQ(seq, 7);
  EXPECT_FLOAT_EQ(last, 0.014f);
  EXPECT_EQ(paths.front(), "header.utime");
  EXPECT_EQ(paths.size(), 3u + 4u + 15u);
}

TEST(WireSchema, RejectsTruncationTrailingBytesAndWrongType) {
  std::vector<uint8_t> buf = Encode(Cloud(5));
  const TypeSchema& type = *FindType("point_cloud_t");
  for (size_t cut : {size_t{0}, size_t{4}, size_t{8}, size_t{20}, buf.size() - 1}) {
    EXPECT_NE(CheckEncoded(type, buf.data(), cut), std::nullopt) << "cut at " << cut;
  }
  std::vector<uint8_t> longer = buf;
  longer.push_back(0);
  EXPECT_NE(CheckEncoded(type, longer.data(), longer.size()), std::nullopt);
  heartbeat_t hb;
  const std::vector<uint8_t> other = Encode(hb);
  const std::optional<std::string> err = CheckEncoded(type, other.data(), other.size());
  ASSERT_NE(err, std::nullopt);
  EXPECT_NE(err->find("fingerprint"), std::string::npos);
}

TEST(WireSchema, RejectsHostileLengthsWithoutAllocating) {
  std::vector<uint8_t> buf = Encode(Cloud(2));
  // Layout after the 8-byte hash: header (utime 8, seq 8, frame: len 4 + "C\0"),
  // source_seq 8, source_utime 8, n 4, n3 4, xyz.
  const size_t n3_at = 8 + 8 + 8 + 4 + 2 + 8 + 8 + 4;
  for (uint32_t hostile : {0x7fffffffu, 0x80000000u, 1000000u}) {
    std::vector<uint8_t> bad = buf;
    bad[n3_at] = hostile >> 24;
    bad[n3_at + 1] = (hostile >> 16) & 0xff;
    bad[n3_at + 2] = (hostile >> 8) & 0xff;
    bad[n3_at + 3] = hostile & 0xff;
    EXPECT_NE(CheckEncoded(*FindType("point_cloud_t"), bad.data(), bad.size()), std::nullopt) << hostile;
  }
}

TEST(WireSchema, RejectsNonFiniteNumbersOnlyWhenAsked) {
  gripper_cmd_t cmd{};
  cmd.header.frame = "C";
  cmd.v[1] = std::numeric_limits<double>::quiet_NaN();
  cmd.mac_size = 0;
  const std::vector<uint8_t> buf = Encode(cmd);
  const TypeSchema& type = *FindType("gripper_cmd_t");
  const std::optional<std::string> err = CheckEncoded(type, buf.data(), buf.size());
  ASSERT_NE(err, std::nullopt);
  EXPECT_NE(err->find("v[1]"), std::string::npos) << *err;
  EXPECT_EQ(CheckEncoded(type, buf.data(), buf.size(), /*require_finite=*/false), std::nullopt);
}

TEST(WireSchema, RejectsStringWithoutTerminator) {
  heartbeat_t hb;
  hb.name = "abc";
  std::vector<uint8_t> buf = Encode(hb);
  // header.frame "" is encoded as length 1 + NUL at offset 8 + 16; make the NUL an 'x'.
  buf[8 + 16 + 4] = 'x';
  EXPECT_NE(CheckEncoded(*FindType("heartbeat_t"), buf.data(), buf.size()), std::nullopt);
}

}  // namespace
}  // namespace femservo::wire

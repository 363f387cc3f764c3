// fake publisher -> femservo record -> femservo replay -> subscriber: every
// message, in order, byte-identical.
#include <algorithm>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/gripper_cmd_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "procs/runtime/clock.h"
#include "procs/runtime/lcm_url.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

// lcm-logger's start-up time varies on a loaded host: publish a probe until it
// reaches the log (flushed every 50 ms), instead of sleeping a guessed time.
bool WaitUntilRecording(LcmNode& node, const std::string& dir, double timeout) {
  const double end = MonotonicSeconds() + timeout;
  const uint8_t probe[1] = {0};
  while (MonotonicSeconds() < end) {
    node.PublishRaw("RR_PROBE", probe, 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      std::error_code ec;
      if (e.path().string().find(".images.") == std::string::npos && std::filesystem::file_size(e.path(), ec) > 0) {
        return true;
      }
    }
  }
  return false;
}

// Size of the main log in `dir` (0 when none yet).
uintmax_t LogBytes(const std::string& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::error_code ec;
    if (e.path().string().find(".images.") == std::string::npos) return std::filesystem::file_size(e.path(), ec);
  }
  return 0;
}

// On a loaded host lcm-logger may still hold messages when asked to stop:
// wait until the log has grown past `start` and then stayed the same size
// for a second (it flushes every 50 ms while it has events).
bool WaitForLogged(const std::string& dir, uintmax_t start, double timeout) {
  const double end = MonotonicSeconds() + timeout;
  uintmax_t last = LogBytes(dir);
  double since = MonotonicSeconds();
  while (MonotonicSeconds() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const uintmax_t now = LogBytes(dir);
    if (now != last) {
      last = now;
      since = MonotonicSeconds();
    } else if (now > start && MonotonicSeconds() - since > 1.0) {
      return true;
    }
  }
  return false;
}

std::vector<std::string> LogsIn(const std::string& dir) {
  std::vector<std::string> logs;
  for (const auto& e : std::filesystem::directory_iterator(dir)) logs.push_back(e.path().string());
  std::sort(logs.begin(), logs.end());
  return logs;
}

TEST(RecordReplay, EveryMessageInOrderByteIdentical) {
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  TestProcess recorder({BinaryPath("femservo"), "record", "--lcm-url", url, "--dir", dir.path(), "--tag", "rr",
                        "--channels", "ROBOT_STATE|GRIPPER_CMD|OBJECT_CLOUD|RR_PROBE"});
  TestNode pub(url);
  ASSERT_TRUE(WaitUntilRecording(pub.node, dir.path(), 30.0)) << recorder.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last probe is written
  const uintmax_t start = LogBytes(dir.path());

  std::vector<std::pair<std::string, std::vector<uint8_t>>> sent;
  auto send = [&](const std::string& channel, const auto& msg) {
    std::vector<uint8_t> buf(msg.getEncodedSize());
    msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
    ASSERT_TRUE(pub.node.PublishRaw(channel, buf.data(), buf.size()));
    sent.emplace_back(channel, buf);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  };
  for (int i = 0; i < 60; ++i) {
    robot_state_t rs{};
    rs.header.seq = i;
    rs.header.utime = 1000 + i;
    rs.header.frame = "B";
    rs.q[0] = 0.01 * i;
    rs.last_cmd_seq = -1;
    send("ROBOT_STATE", rs);
    if (i % 3 == 0) {
      gripper_cmd_t cmd{};
      cmd.header.seq = i / 3;
      cmd.header.frame = "C";
      cmd.v[0] = 0.001 * i;
      cmd.mac_size = 0;
      send("GRIPPER_CMD", cmd);
    }
    if (i % 10 == 0) {
      point_cloud_t cloud{};
      cloud.header.seq = i / 10;
      cloud.header.frame = "C";
      cloud.n = 2000;
      cloud.n3 = 6000;
      cloud.xyz.assign(6000, 0.25f + 0.001f * i);
      send("OBJECT_CLOUD", cloud);
    }
  }
  // A channel the recorder was told to leave out.
  robot_state_t other{};
  other.header.frame = "B";
  std::vector<uint8_t> other_buf(other.getEncodedSize());
  other.encode(other_buf.data(), 0, static_cast<int>(other_buf.size()));
  pub.node.PublishRaw("NOT_RECORDED", other_buf.data(), other_buf.size());
  EXPECT_TRUE(WaitForLogged(dir.path(), start, 30.0));
  EXPECT_EQ(recorder.Stop(10.0), 0) << recorder.output();

  const std::vector<std::string> logs = LogsIn(dir.path());
  ASSERT_EQ(logs.size(), 1u) << "images are recorded only with --images";
  const std::string log = logs[0];
  EXPECT_NE(log.find("_rr.lcmlog"), std::string::npos) << log;

  // Replay onto a fresh URL and compare.
  // The subscriber gets a large receive buffer: the 24 KB clouds must not
  // overflow the default one while this test is descheduled on a busy host.
  const std::string replay_url = WithUrlOption(UniqueLcmUrl(), "recv_buf_size", "4194304");
  TestNode sub(replay_url);
  RawCollector got(sub.node, "ROBOT_STATE|GRIPPER_CMD|OBJECT_CLOUD|NOT_RECORDED");
  sub.node.Start();
  // --commands: this log's GRIPPER_CMDs are played too (no bridge listens here).
  TestProcess player({BinaryPath("femservo"), "replay", log, "--lcm-url", replay_url, "--speed", "1", "--commands"});
  EXPECT_EQ(player.Wait(60.0), 0) << player.output();
  ASSERT_TRUE(got.WaitForCount(sent.size(), 10.0)) << "got " << got.messages().size() << " of " << sent.size();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::vector<RawCollector::Message> received = got.messages();
  ASSERT_EQ(received.size(), sent.size());
  for (size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(received[i].channel, sent[i].first) << "message " << i;
    EXPECT_TRUE(received[i].data == sent[i].second) << "message " << i << " differs";
  }
}

TEST(RecordReplay, DumpDecodesTheLog) {
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  TestProcess recorder({BinaryPath("femservo"), "record", "--lcm-url", url, "--dir", dir.path()});
  TestNode pub(url);
  ASSERT_TRUE(WaitUntilRecording(pub.node, dir.path(), 30.0)) << recorder.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const uintmax_t start = LogBytes(dir.path());
  for (int i = 0; i < 5; ++i) {
    gripper_cmd_t cmd{};
    cmd.header.seq = 40 + i;
    cmd.header.frame = "C";
    cmd.v[2] = 0.5;
    cmd.mac_size = 0;
    pub.node.Publish("GRIPPER_CMD", cmd);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(WaitForLogged(dir.path(), start, 30.0));
  ASSERT_EQ(recorder.Stop(10.0), 0) << recorder.output();
  const std::vector<std::string> logs = LogsIn(dir.path());
  ASSERT_EQ(logs.size(), 1u);

  TestProcess text({BinaryPath("femservo"), "dump", logs[0]});
  ASSERT_EQ(text.Wait(30.0), 0) << text.output();
  const std::string out = text.output();
  EXPECT_NE(out.find("GRIPPER_CMD gripper_cmd_t header.utime=0 header.seq=44 header.frame=\"C\""), std::string::npos)
      << out;
  EXPECT_NE(out.find("v[2]=0.5"), std::string::npos) << out;

  EXPECT_NE(out.find("RR_PROBE <unknown type, 1 bytes>"), std::string::npos) << out;

  TestProcess csv({BinaryPath("femservo"), "dump", logs[0], "--csv", "--channel", "GRIPPER_CMD"});
  ASSERT_EQ(csv.Wait(30.0), 0) << csv.output();
  const std::string table = csv.output();
  EXPECT_EQ(table.rfind("log_utime,channel,header.utime,header.seq,header.frame", 0), 0u) << table;
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 6) << table;
}

}  // namespace
}  // namespace femservo::testing

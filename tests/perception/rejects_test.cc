// Malformed CAMERA_RGBD frames (size mismatch, unknown encoding, zero or NaN
// intrinsics, truncated JPEG, garbage) are rejected and counted in HEARTBEAT
// by the segmenter and the marker tracker, which keep running and answer the
// next good frame with its source seq.
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/feature_points_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "perception/sim_camera.h"
#include "procs/runtime/lcm_url.h"
#include "procs/translators/rgbd_frame_translator.h"
#include "tests/harness/process_harness.h"
#include "tests/perception/perception_fixtures.h"

namespace femservo::testing {
namespace {

std::vector<uint8_t> Encode(const rgbd_frame_t& m) {
  std::vector<uint8_t> buf(static_cast<size_t>(m.getEncodedSize()));
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

TEST(PerceptionRejects, MalformedFramesAreCountedAndTheProcessesGoOn) {
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  const std::string tracker_cfg = WriteFile(dir.File("tracker.yaml"), "expected_ids: [0, 5, 12, 23, 42]\n");
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  Collector<point_cloud_t> clouds(test.node, "OBJECT_CLOUD");
  Collector<feature_points_t> features(test.node, "FEATURE_POINTS");
  test.node.Start();
  TestNode images(ImageLcmUrl(url));
  images.node.Start();
  TestProcess segmenter({BinaryPath("femservo_segmenter"), "--lcm-url", url});
  TestProcess tracker({BinaryPath("femservo_marker_tracker"), "--config", tracker_cfg, "--lcm-url", url});
  for (const char* name : {"segmenter", "marker_tracker"}) {
    ASSERT_TRUE(WaitForHeartbeat(heartbeats, name, 20.0, [](const heartbeat_t& h) {
      return h.state == heartbeat_t::STATE_RUNNING;
    })) << name << "\n" << segmenter.output() << tracker.output();
  }

  perception::SimCamera cam(perception::SimCameraOptions{});
  const rgbd_frame_t good =
      RgbdImageToMessage(cam.Render(TestScene(), 1000, 5000000),
                         {perception::ColorEncoding::kJpeg, perception::DepthEncoding::kPng, 90, 1});
  std::vector<rgbd_frame_t> bad(5, good);
  bad[0].width = 320;                                    // decoded images are 640 wide
  bad[1].color_encoding = 9;                             // unknown encoding
  bad[2].fx = 0.0;                                       // zero intrinsics
  bad[3].cy = std::numeric_limits<double>::quiet_NaN();  // NaN intrinsics
  bad[4].color_data.resize(bad[4].color_data.size() / 3);  // truncated JPEG
  bad[4].color_size = static_cast<int32_t>(bad[4].color_data.size());
  std::vector<std::vector<uint8_t>> wire;
  for (const rgbd_frame_t& b : bad) wire.push_back(Encode(b));
  std::vector<uint8_t> cut = Encode(good);
  cut.resize(cut.size() / 2);
  wire.push_back(cut);                                   // truncated message
  wire.push_back({0xde, 0xad, 0xbe, 0xef});              // garbage
  const int64_t expected = static_cast<int64_t>(wire.size());
  // Spaced out so a queued bad frame is never replaced (counted dropped) before it is checked.
  for (const std::vector<uint8_t>& w : wire) {
    images.node.PublishRaw("CAMERA_RGBD", w.data(), w.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
  }
  for (const char* name : {"segmenter", "marker_tracker"}) {
    const std::optional<heartbeat_t> hb = WaitForHeartbeat(heartbeats, name, 20.0, [&](const heartbeat_t& h) {
      return h.rejected >= expected;
    });
    ASSERT_TRUE(hb) << name;
    EXPECT_EQ(hb->rejected, expected) << name;
  }
  EXPECT_TRUE(clouds.messages().empty());
  EXPECT_TRUE(features.messages().empty());
  EXPECT_TRUE(segmenter.running());
  EXPECT_TRUE(tracker.running());

  const std::vector<uint8_t> ok = Encode(good);
  images.node.PublishRaw("CAMERA_RGBD", ok.data(), ok.size());
  ASSERT_TRUE(clouds.WaitForCount(1, 10.0)) << segmenter.output();
  ASSERT_TRUE(features.WaitForCount(1, 10.0)) << tracker.output();
  EXPECT_EQ(clouds.messages()[0].source_seq, 1000);
  EXPECT_EQ(clouds.messages()[0].source_utime, 5000000);
  EXPECT_EQ(features.messages()[0].source_seq, 1000);
  EXPECT_EQ(features.messages()[0].header.utime, 5000000);
  EXPECT_NE(segmenter.output().find("rejected a frame on CAMERA_RGBD"), std::string::npos);
  EXPECT_NE(tracker.output().find("rejected a message on CAMERA_RGBD"), std::string::npos);
  EXPECT_EQ(segmenter.Stop(), 0);
  EXPECT_EQ(tracker.Stop(), 0);
}

}  // namespace
}  // namespace femservo::testing

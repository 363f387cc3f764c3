// camera_capture with its realsense backend on the librealsense2 stand-in
// (femservo_camera_capture_rs_standin, a real process): the device's
// intrinsics and depth units in CAMERA_RGBD, and an unplugged device reported
// in HEARTBEAT (degraded, with the reason) until it is back and frames flow
// again, without a restart of the process.
#include <mutex>
#include <vector>

#include <gtest/gtest.h>

#include "femservo/rgbd_frame_t.hpp"
#include "procs/runtime/lcm_url.h"
#include "tests/harness/process_harness.h"
#include "tests/perception/perception_fixtures.h"

namespace femservo::testing {
namespace {

const std::string kStandIn = FEMSERVO_BINARY_DIR "/procs/camera_capture/femservo_camera_capture_rs_standin";

TEST(RealsenseProcess, ReportsAnUnpluggedCameraInHeartbeatAndRecovers) {
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  const std::string cfg = WriteFile(dir.File("camera.yaml"),
                                    "backend: realsense\nrate: 30\n"
                                    "realsense: {frame_timeout: 0.05, device_timeout: 0.5, reconnect_period: 0.5}\n");
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestNode images(ImageLcmUrl(url));
  Collector<rgbd_frame_t> frames(images.node, "CAMERA_RGBD");
  const auto receiving = images.node.StartReceiving();
  // The stand-in device: unplugged after 60 frames, for 3 s.
  TestProcess camera({kStandIn, "--config", cfg, "--lcm-url", url},
                     {"FEMSERVO_RS2_MOCK=unplug_after_frames=60,unplug_seconds=3"});
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "camera_capture", 20.0, [](const heartbeat_t& h) {
    return h.state == heartbeat_t::STATE_RUNNING;
  })) << camera.output();
  ASSERT_TRUE(frames.WaitForCount(5, 10.0)) << camera.output();
  const rgbd_frame_t first = frames.messages().front();
  EXPECT_EQ(first.fx, 615.5);  // the stand-in's colour intrinsics, not the config's 615
  EXPECT_EQ(first.cx, 321.25);
  EXPECT_EQ(first.depth_scale, static_cast<double>(0.001f));
  EXPECT_EQ(first.width, 640);

  const std::optional<heartbeat_t> lost = WaitForHeartbeat(
      heartbeats, "camera_capture", 20.0, [](const heartbeat_t& h) { return h.state == heartbeat_t::STATE_DEGRADED; });
  ASSERT_TRUE(lost) << camera.output();
  EXPECT_NE(lost->detail.find("RealSense"), std::string::npos) << lost->detail;
  std::printf("while unplugged: state degraded, detail \"%s\", dropped %lld\n", lost->detail.c_str(),
              static_cast<long long>(lost->dropped));
  EXPECT_GT(lost->dropped, 0);
  const size_t frames_when_lost = frames.size();
  EXPECT_LE(frames_when_lost, 62u);  // the stand-in's 60, and none while unplugged
  const std::optional<heartbeat_t> back =
      WaitForHeartbeat(heartbeats, "camera_capture", 30.0,
                       [](const heartbeat_t& h) { return h.state == heartbeat_t::STATE_RUNNING && h.detail.empty(); });
  ASSERT_TRUE(back) << camera.output();
  ASSERT_TRUE(frames.WaitForCount(frames_when_lost + 10, 10.0)) << camera.output();
  EXPECT_TRUE(camera.running());
  const std::string log = camera.output();
  EXPECT_NE(log.find("RealSense lost: no frame set for"), std::string::npos) << log;
  EXPECT_NE(log.find("No device connected"), std::string::npos) << log;  // a restart refused while unplugged
  EXPECT_EQ(camera.Stop(), 0) << camera.output();
}

TEST(RealsenseProcess, AWrongDepthScaleIsRejectedAndSaidInHeartbeat) {
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  // The stand-in's plane is 0.5 m away; with 0.125 mm units its depths are
  // right, but a working range of [0.1, 0.3] m refuses them, saying so.
  const std::string cfg = WriteFile(dir.File("camera.yaml"), "backend: realsense\nrate: 30\nmax_depth: 0.3\n");
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestNode images(ImageLcmUrl(url));
  Collector<rgbd_frame_t> frames(images.node, "CAMERA_RGBD");
  const auto receiving = images.node.StartReceiving();
  TestProcess camera({kStandIn, "--config", cfg, "--lcm-url", url}, {"FEMSERVO_RS2_MOCK=depth_units=0.000125"});
  const std::optional<heartbeat_t> hb = WaitForHeartbeat(heartbeats, "camera_capture", 20.0, [](const heartbeat_t& h) {
    return h.state == heartbeat_t::STATE_DEGRADED && h.rejected > 5;
  });
  ASSERT_TRUE(hb) << camera.output();
  EXPECT_NE(hb->detail.find("median depth 0.50 m (depth_scale 0.000125 m per unit) is outside the working range"),
            std::string::npos)
      << hb->detail;
  EXPECT_EQ(frames.size(), 0u);
  EXPECT_EQ(camera.Stop(), 0) << camera.output();
}

}  // namespace
}  // namespace femservo::testing

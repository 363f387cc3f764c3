// RealsenseRgbdSource through the librealsense2 stand-in (test/mock_realsense).
#include "procs/camera_capture/realsense_rgbd_source.h"

#include <cstring>

#include <gtest/gtest.h>

#include "procs/translators/rgbd_frame_translator.h"
#include "realsense_mock.h"

namespace femservo {
namespace {

constexpr int64_t kT0 = 1'700'000'000'000'000;  // us
int64_t At(double s) { return kT0 + static_cast<int64_t>(s * 1e6); }

RealsenseOptions FastOptions() {
  RealsenseOptions o;
  o.frame_timeout = 0.005;
  o.device_timeout = 0.3;
  o.reconnect_period = 0.5;
  return o;
}

TEST(RealsenseBackend, RequestsRgbAndZ16AtTheConfiguredSizeAndRate) {
  rs2_mock::Reset();
  RealsenseOptions o = FastOptions();
  o.serial = "012345678901";
  RealsenseRgbdSource source(o, 640, 480, 30);
  ASSERT_TRUE(source.Grab(0, At(0)));
  const rs2_mock::Script& s = rs2_mock::script();
  EXPECT_EQ(s.starts, 1);
  EXPECT_EQ(s.requested_serial, "012345678901");
  ASSERT_EQ(s.requests.size(), 2u);
  EXPECT_EQ(s.requests[0].stream, RS2_STREAM_COLOR);
  EXPECT_EQ(s.requests[0].format, RS2_FORMAT_RGB8);
  EXPECT_EQ(s.requests[1].stream, RS2_STREAM_DEPTH);
  EXPECT_EQ(s.requests[1].format, RS2_FORMAT_Z16);
  for (const rs2_mock::StreamRequest& r : s.requests) {
    EXPECT_EQ(r.width, 640);
    EXPECT_EQ(r.height, 480);
    EXPECT_EQ(r.framerate, 30);
  }
  EXPECT_EQ(s.last_timeout_ms, 5u);
}

TEST(RealsenseBackend, PublishesDepthAlignedToColour) {
  rs2_mock::Reset();
  rs2_mock::Script& s = rs2_mock::script();
  rs2_mock::DeviceFrame f = rs2_mock::MakeFrame(s, 0);
  f.depth.assign(f.depth.size(), 111);   // the depth camera's own grid
  f.depth_aligned.assign(640 * 480, 0);  // registered into the colour grid
  for (size_t i = 0; i < f.depth_aligned.size(); ++i) f.depth_aligned[i] = static_cast<uint16_t>(i % 5000);
  const std::vector<uint16_t> aligned = f.depth_aligned;
  s.frames.push_back(f);
  RealsenseRgbdSource source(FastOptions(), 640, 480, 30);
  const std::optional<perception::RgbdImage> img = source.Grab(3, At(0));
  ASSERT_TRUE(img);
  EXPECT_EQ(s.align_to, RS2_STREAM_COLOR);
  EXPECT_EQ(s.aligned, 1);
  ASSERT_EQ(img->depth.type(), CV_16UC1);
  ASSERT_EQ(img->depth.cols, 640);
  ASSERT_EQ(img->depth.rows, 480);
  EXPECT_EQ(std::memcmp(img->depth.ptr<uint16_t>(0), aligned.data(), 2 * aligned.size()), 0);
  EXPECT_EQ(img->seq, 3);
}

TEST(RealsenseBackend, CarriesTheColourIntrinsicsAndDepthUnitsIntoTheFrameMessage) {
  rs2_mock::Reset();
  rs2_mock::Script& s = rs2_mock::script();
  s.color = {640, 480, 322.5f, 241.25f, 611.5f, 612.25f, RS2_DISTORTION_INVERSE_BROWN_CONRADY, {0, 0, 0, 0, 0}};
  s.depth_units = 0.000125f;  // a D405-like camera: 0.125 mm per unit
  RealsenseRgbdSource source(FastOptions(), 640, 480, 30);
  const std::optional<perception::RgbdImage> img = source.Grab(0, At(0));
  ASSERT_TRUE(img);
  const rgbd_frame_t m = RgbdImageToMessage(*img, RgbdEncoding{});
  EXPECT_EQ(m.width, 640);
  EXPECT_EQ(m.height, 480);
  EXPECT_EQ(m.fx, 611.5);  // the colour camera's, not the depth camera's 385
  EXPECT_EQ(m.fy, 612.25);
  EXPECT_EQ(m.cx, 322.5);
  EXPECT_EQ(m.cy, 241.25);
  EXPECT_EQ(m.depth_scale, static_cast<double>(0.000125f));
  EXPECT_FALSE(CheckRgbdFrame(m).has_value());
  // The synthetic plane at 0.5 m reads 0.5 m with those units.
  EXPECT_NEAR(img->DepthAt(320, 240), 0.5, 1e-4);
}

TEST(RealsenseBackend, CarriesTheColourLensIntoTheFrameMessage) {
  rs2_mock::Reset();
  rs2_mock::Script& s = rs2_mock::script();
  s.color = {640,
             480,
             322.5f,
             241.25f,
             611.5f,
             612.25f,
             RS2_DISTORTION_INVERSE_BROWN_CONRADY,
             {0.125f, -0.25f, 0.001f, -0.002f, 0.0625f}};
  RealsenseRgbdSource source(FastOptions(), 640, 480, 30);
  const std::optional<perception::RgbdImage> img = source.Grab(0, At(0));
  ASSERT_TRUE(img);
  const rgbd_frame_t m = RgbdImageToMessage(*img, RgbdEncoding{});
  EXPECT_EQ(m.distortion_model, rgbd_frame_t::DISTORTION_INVERSE_BROWN_CONRADY);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(m.distortion[i], static_cast<double>(s.color.coeffs[i])) << i;
  // And the decoded frame back-projects through it: librealsense's
  // deprojection for this model applies the polynomial to K^-1 pixel.
  const perception::RgbdImage back = RgbdImageFromMessage(m);
  const Eigen::Vector2d n = back.intrinsics.Normalize(600.0, 50.0);
  const Eigen::Vector2d d((600.0 - 322.5) / 611.5, (50.0 - 241.25) / 612.25);
  EXPECT_LT((n - perception::BrownConradyPolynomial(back.intrinsics.distortion, d)).norm(), 1e-7);
  EXPECT_GT((n - d).norm(), 1e-3);  // the lens matters in that corner

  rs2_mock::Reset();
  rs2_mock::script().color.model = RS2_DISTORTION_KANNALA_BRANDT4;  // a fisheye (T265): no model here
  RealsenseRgbdSource fisheye(FastOptions(), 640, 480, 30);
  EXPECT_FALSE(fisheye.Grab(0, At(0)));
  EXPECT_NE(fisheye.status().problem.find("Kannala Brandt4"), std::string::npos) << fisheye.status().problem;
}

TEST(RealsenseBackend, StampsWithTheDeviceClockOnlyInAHostDomain) {
  rs2_mock::Reset();
  rs2_mock::Script& s = rs2_mock::script();
  rs2_mock::DeviceFrame f = rs2_mock::MakeFrame(s, 0);
  f.timestamp_ms = 1'700'000'000'123.25;
  f.domain = RS2_TIMESTAMP_DOMAIN_GLOBAL_TIME;
  s.frames.push_back(f);
  f.domain = RS2_TIMESTAMP_DOMAIN_HARDWARE_CLOCK;  // the camera's own clock: not comparable to the host's
  f.timestamp_ms = 5123.0;
  s.frames.push_back(f);
  RealsenseRgbdSource source(FastOptions(), 640, 480, 30);
  EXPECT_EQ(source.Grab(0, At(0))->utime, 1'700'000'000'123'250);
  EXPECT_EQ(source.Grab(1, At(0.033))->utime, At(0.033));
}

TEST(RealsenseBackend, ATimeoutIsADroppedFrameNotAFault) {
  rs2_mock::Reset();
  rs2_mock::script().drop_next = 2;
  RealsenseRgbdSource source(FastOptions(), 640, 480, 30);
  EXPECT_FALSE(source.Grab(0, At(0.0)));
  EXPECT_FALSE(source.Grab(0, At(0.033)));
  EXPECT_EQ(source.status().dropped, 2);
  EXPECT_EQ(source.status().problem, "");
  EXPECT_TRUE(source.Grab(0, At(0.066)));
  EXPECT_EQ(rs2_mock::script().stops, 0);
}

TEST(RealsenseBackend, AnUnpluggedDeviceIsReportedAndRestartedWhenItReturns) {
  rs2_mock::Reset();
  rs2_mock::Script& s = rs2_mock::script();
  RealsenseRgbdSource source(FastOptions(), 640, 480, 30);
  ASSERT_TRUE(source.Grab(0, At(0.0)));
  s.connected = false;  // librealsense's try_wait_for_frames then only times out
  EXPECT_FALSE(source.Grab(1, At(0.1)));
  EXPECT_FALSE(source.Grab(1, At(0.2)));
  EXPECT_EQ(source.status().problem, "");  // 0.2 s of silence: dropped frames so far
  EXPECT_FALSE(source.Grab(1, At(0.4)));
  EXPECT_NE(source.status().problem.find("RealSense lost: no frame set for 0.4 s"), std::string::npos)
      << source.status().problem;
  EXPECT_EQ(s.stops, 1);
  EXPECT_FALSE(source.Grab(1, At(0.45)));  // the first restart: refused while unplugged
  EXPECT_EQ(s.failed_starts, 1);
  EXPECT_NE(source.status().problem.find("No device connected"), std::string::npos) << source.status().problem;
  EXPECT_FALSE(source.Grab(1, At(0.8)));  // within reconnect_period: no new attempt
  EXPECT_EQ(s.failed_starts, 1);
  s.connected = true;
  EXPECT_TRUE(source.Grab(1, At(0.95)));
  EXPECT_EQ(s.starts, 2);
  EXPECT_EQ(source.status().problem, "");
  EXPECT_GE(source.status().dropped, 3);
}

TEST(RealsenseBackend, AnRs2ErrorFromTheDeviceIsReportedAtOnce) {
  rs2_mock::Reset();
  rs2_mock::Script& s = rs2_mock::script();
  s.disconnect_throws = true;
  RealsenseRgbdSource source(FastOptions(), 640, 480, 30);
  ASSERT_TRUE(source.Grab(0, At(0.0)));
  s.connected = false;
  EXPECT_FALSE(source.Grab(1, At(0.033)));
  EXPECT_NE(source.status().problem.find("RealSense lost: Camera disconnected"), std::string::npos)
      << source.status().problem;
  EXPECT_NE(source.status().problem.find("rs2_pipeline_try_wait_for_frames"), std::string::npos);
  s.connected = true;
  EXPECT_TRUE(source.Grab(1, At(0.066)));  // restarted at the next tick
  EXPECT_EQ(s.starts, 2);
}

TEST(RealsenseBackend, NoDeviceAtStartIsReportedAndPickedUpLater) {
  rs2_mock::Reset();
  rs2_mock::script().connected = false;
  RealsenseRgbdSource source(FastOptions(), 640, 480, 30);
  EXPECT_FALSE(source.Grab(0, At(0.0)));
  EXPECT_NE(source.status().problem.find("cannot start it: No device connected"), std::string::npos)
      << source.status().problem;
  rs2_mock::script().connected = true;
  EXPECT_TRUE(source.Grab(0, At(0.6)));
}

TEST(RealsenseBackend, AnUnsupportedModeIsReportedNotThrown) {
  rs2_mock::Reset();
  RealsenseRgbdSource source(FastOptions(), 640, 480, 25);  // no 25 fps mode
  EXPECT_FALSE(source.Grab(0, At(0.0)));
  EXPECT_NE(source.status().problem.find("Couldn't resolve requests"), std::string::npos) << source.status().problem;
}

TEST(RealsenseBackend, ZeroDepthUnitsAreARejectedFrame) {
  rs2_mock::Reset();
  rs2_mock::script().depth_units = 0.0f;
  RealsenseRgbdSource source(FastOptions(), 640, 480, 30);
  EXPECT_FALSE(source.Grab(0, At(0.0)));
  EXPECT_EQ(source.status().rejected, 1);
  EXPECT_NE(source.status().problem.find("depth units"), std::string::npos) << source.status().problem;
}

}  // namespace
}  // namespace femservo

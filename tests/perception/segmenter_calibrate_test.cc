// femservo_segmenter --calibrate: thresholds proposed from a sample frame and
// a region, written into the segmenter's YAML (other keys kept), then used.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/sim_camera.h"
#include "tests/harness/process_harness.h"
#include "tests/perception/perception_fixtures.h"

namespace femservo::testing {
namespace {

std::string Read(const std::string& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

TEST(SegmenterCalibrate, ProposesAndWritesThresholds) {
  TempDir dir;
  perception::SimCameraOptions o;
  o.object_rgb = {60, 200, 60};  // a green object this time
  perception::SimCamera cam(o);
  const perception::RgbdImage img = cam.Render(TestScene(), 0, 0);
  cv::Mat bgr;
  cv::cvtColor(img.color, bgr, cv::COLOR_RGB2BGR);
  ASSERT_TRUE(cv::imwrite(dir.File("frame.png"), bgr));
  const std::string cfg = WriteFile(dir.File("segmenter.yaml"), "voxel_leaf: 0.005\n");

  TestProcess ok({BinaryPath("femservo_segmenter"), "--calibrate", dir.File("frame.png"), "--roi", "370,290,25,25",
                  "--write", cfg, "--lcm-url", UniqueLcmUrl()});
  ASSERT_EQ(ok.Wait(20.0), 0) << ok.output();
  EXPECT_NE(ok.output().find("hsv: {h_min: "), std::string::npos) << ok.output();
  const std::string written = Read(cfg);
  EXPECT_NE(written.find("voxel_leaf: 0.005"), std::string::npos) << written;
  EXPECT_NE(written.find("hsv:"), std::string::npos) << written;
  // Green (hue ~60 in OpenCV units) is inside the proposed hue range.
  const size_t at = written.find("h_min: ");
  ASSERT_NE(at, std::string::npos);
  const int h_min = std::stoi(written.substr(at + 7));
  EXPECT_GT(h_min, 40);
  EXPECT_LT(h_min, 60);

  // The written file is a valid segmenter config: the process starts with it.
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestProcess seg({BinaryPath("femservo_segmenter"), "--config", cfg, "--lcm-url", url});
  EXPECT_TRUE(WaitForHeartbeat(heartbeats, "segmenter", 20.0, [](const heartbeat_t& h) {
    return h.state == heartbeat_t::STATE_RUNNING;
  })) << seg.output();
  EXPECT_EQ(seg.Stop(), 0);

  TestProcess bad_roi({BinaryPath("femservo_segmenter"), "--calibrate", dir.File("frame.png"), "--roi", "600,400,100,100",
                       "--lcm-url", UniqueLcmUrl()});
  EXPECT_EQ(bad_roi.Wait(20.0), 2) << bad_roi.output();
  TestProcess no_file({BinaryPath("femservo_segmenter"), "--calibrate", dir.File("none.png"), "--roi", "1,1,5,5",
                       "--lcm-url", UniqueLcmUrl()});
  EXPECT_EQ(no_file.Wait(20.0), 2) << no_file.output();
}

}  // namespace
}  // namespace femservo::testing

// The chain fake SIM_OBJECT_TRUTH -> camera_capture -> segmenter and
// marker_tracker (real binaries): OBJECT_CLOUD lies on the true sphere and
// FEATURE_POINTS match the true marker centres, each carrying the seq and
// utime of a CAMERA_RGBD frame that was really published; through a pinhole
// and through a distorted lens the frames declare.
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/feature_points_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "femservo/rgbd_frame_t.hpp"
#include "procs/runtime/lcm_url.h"
#include "procs/translators/cloud_translator.h"
#include "tests/harness/process_harness.h"
#include "tests/perception/perception_fixtures.h"

namespace femservo::testing {
namespace {

struct Encodings {
  std::string color, depth;
  bool lens = false;  ///< a wide-angle Brown-Conrady lens on the camera
};
void PrintTo(const Encodings& e, std::ostream* os) { *os << e.color << "/" << e.depth << (e.lens ? "/lens" : ""); }

/// ~40 px of barrel distortion in the corners: the frames carry it, and the
/// cloud and features must be as true as through a pinhole.
constexpr const char* kLensConfig =
    "intrinsics: {width_px: 640, height_px: 480, fx_px: 615, fy_px: 615, cx_px: 322.5, cy_px: 238.25,\n"
    "  distortion_model: brown_conrady, distortion: [-0.28, 0.11, 0.0012, -0.0009, -0.02]}\n";

class Pipeline : public ::testing::TestWithParam<Encodings> {};

TEST_P(Pipeline, CloudAndFeaturesMatchTheTruthAndTheirSourceFrames) {
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  const std::string camera_cfg = WriteFile(dir.File("camera.yaml"), "rate: 30\ncolor_encoding: " + GetParam().color +
                                                                        "\ndepth_encoding: " + GetParam().depth + "\n" +
                                                                        (GetParam().lens ? kLensConfig : ""));
  const std::string tracker_cfg =
      WriteFile(dir.File("tracker.yaml"), "expected_ids: [0, 5, 12, 23, 42, 99]\ntag_size: 0.03\n");
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  Collector<point_cloud_t> clouds(test.node, "OBJECT_CLOUD");
  Collector<feature_points_t> features(test.node, "FEATURE_POINTS");
  test.node.Start();
  TestNode images(ImageLcmUrl(url));
  std::mutex mutex;
  std::map<int64_t, int64_t> frame_utime;  // seq -> utime of every CAMERA_RGBD seen
  std::map<int, int> lens_models;          // distortion_model -> frames
  images.node.Subscribe<rgbd_frame_t>("CAMERA_RGBD", [&](const rgbd_frame_t& f, const RxInfo&) {
    std::lock_guard<std::mutex> lock(mutex);
    frame_utime[f.header.seq] = f.header.utime;
    lens_models[f.distortion_model]++;
  });
  const auto images_receiving = images.node.StartReceiving();  // stops before `frame_utime` dies

  TestProcess segmenter({BinaryPath("femservo_segmenter"), "--lcm-url", url, "--pcd-dir", dir.File("clouds")});
  TestProcess tracker({BinaryPath("femservo_marker_tracker"), "--config", tracker_cfg, "--lcm-url", url});
  for (const char* name : {"segmenter", "marker_tracker"}) {
    ASSERT_TRUE(WaitForHeartbeat(heartbeats, name, 20.0, [](const heartbeat_t& h) {
      return h.state == heartbeat_t::STATE_RUNNING;
    })) << name << "\n" << segmenter.output() << tracker.output();
  }
  const perception::SceneTruth scene = TestScene();
  TruthPublisher truth(test.node, scene);
  TestProcess camera({BinaryPath("femservo_camera_capture"), "--config", camera_cfg, "--lcm-url", url});
  ASSERT_TRUE(clouds.WaitForCount(15, 30.0)) << camera.output() << segmenter.output();
  ASSERT_TRUE(features.WaitForCount(15, 30.0)) << camera.output() << tracker.output();

  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last frames reach the test's image node too
  const Eigen::Vector3d centre(0.01, 0.02, 0.72);
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(lens_models.size(), 1u);
  EXPECT_EQ(lens_models.begin()->first,
            GetParam().lens ? rgbd_frame_t::DISTORTION_BROWN_CONRADY : rgbd_frame_t::DISTORTION_NONE);
  double sum = 0.0;
  size_t points = 0;
  for (const point_cloud_t& c : clouds.messages()) {
    ASSERT_EQ(frame_utime.count(c.source_seq), 1u) << "cloud from an unknown frame " << c.source_seq;
    EXPECT_EQ(frame_utime[c.source_seq], c.source_utime);
    EXPECT_EQ(c.header.frame, "C");
    EXPECT_GT(c.n, 500);
    for (const Eigen::Vector3f& p : CloudFromMessage(c)) {
      sum += std::abs((p.cast<double>() - centre).norm() - 0.12);
      ++points;
    }
  }
  const double mean_distance = sum / points;
  std::printf("[%s/%s] %zu clouds, mean point-to-sphere %.2f mm\n", GetParam().color.c_str(), GetParam().depth.c_str(),
              clouds.messages().size(), 1e3 * mean_distance);
  EXPECT_LT(mean_distance, 0.0015);  // sensor noise at 0.6 m: 2.2 mm std

  double worst = 0.0;
  for (const feature_points_t& f : features.messages()) {
    ASSERT_EQ(frame_utime.count(f.source_seq), 1u) << "features from an unknown frame " << f.source_seq;
    EXPECT_EQ(frame_utime[f.source_seq], f.source_utime);
    ASSERT_EQ(f.n, 6);
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(f.ids[i], kMarkerIds[i]);
      ASSERT_TRUE(f.valid[i]) << "id " << f.ids[i] << " frame " << f.source_seq;
      const Eigen::Vector3d p(f.p_C[3 * i], f.p_C[3 * i + 1], f.p_C[3 * i + 2]);
      worst = std::max(worst, (p - scene.markers[i].p_CM).norm());
    }
    EXPECT_EQ(f.ids[5], 99);
    EXPECT_FALSE(f.valid[5]);  // expected but not in the scene: reported invalid, not absent
  }
  std::printf("[%s/%s] %zu feature messages, worst marker error %.2f mm\n", GetParam().color.c_str(),
              GetParam().depth.c_str(), features.messages().size(), 1e3 * worst);
  EXPECT_LT(worst, 0.003);
  for (TestProcess* p : {&camera, &segmenter, &tracker}) EXPECT_EQ(p->Stop(), 0) << p->output();
  // --pcd-dir: every cloud also written as a binary .pcd, named by its source seq.
  const std::string pcd = dir.File("clouds") + "/cloud_" + std::to_string(clouds.messages()[0].source_seq) + ".pcd";
  std::ifstream file(pcd);
  std::string first_line;
  std::getline(file, first_line);
  EXPECT_EQ(first_line.rfind("# .PCD", 0), 0u) << pcd;
}

INSTANTIATE_TEST_SUITE_P(Encodings, Pipeline,
                         ::testing::Values(Encodings{"raw", "raw"}, Encodings{"jpeg", "png"},
                                           Encodings{"raw", "raw", true}),
                         [](const ::testing::TestParamInfo<Encodings>& i) {
                           return i.param.color + "_" + i.param.depth + (i.param.lens ? "_lens" : "");
                         });

}  // namespace
}  // namespace femservo::testing

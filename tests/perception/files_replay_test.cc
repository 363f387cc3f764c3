// A recorded sim session played back through the files backend: the chain
// sim camera -> segmenter, marker_tracker (real binaries) is recorded, its
// CAMERA_RGBD frames exported with `femservo export-frames`, played by
// camera_capture's files backend into fresh segmenter and marker_tracker
// processes, which must give the same OBJECT_CLOUD and FEATURE_POINTS for
// the same frames (matched by the frame's utime, which the files backend
// keeps). Exactly the same: the two processes are deterministic per frame
// and the PNG round trip is lossless.
#include <map>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "femservo/feature_points_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "procs/runtime/lcm_url.h"
#include "tests/harness/process_harness.h"
#include "tests/perception/perception_fixtures.h"

namespace femservo::testing {
namespace {

struct Outputs {
  std::map<int64_t, point_cloud_t> clouds;  // by source_utime
  std::map<int64_t, feature_points_t> features;
};

const char* kTrackerConfig = "expected_ids: [0, 5, 12, 23, 42]\ntag_size: 0.03\n";

// Runs segmenter and marker_tracker on `url` while `feed` makes frames;
// returns what they published once `frames` clouds and feature sets came.
Outputs RunPerception(const std::string& url, const TempDir& dir, size_t frames,
                      const std::function<std::unique_ptr<TestProcess>(TestNode&)>& feed) {
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  Collector<point_cloud_t> clouds(test.node, "OBJECT_CLOUD");
  Collector<feature_points_t> features(test.node, "FEATURE_POINTS");
  test.node.Start();
  const std::string tracker_cfg = WriteFile(dir.File("tracker.yaml"), kTrackerConfig);
  TestProcess segmenter({BinaryPath("femservo_segmenter"), "--lcm-url", url});
  TestProcess tracker({BinaryPath("femservo_marker_tracker"), "--config", tracker_cfg, "--lcm-url", url});
  for (const char* name : {"segmenter", "marker_tracker"}) {
    EXPECT_TRUE(WaitForHeartbeat(heartbeats, name, 20.0, [](const heartbeat_t& h) {
      return h.state == heartbeat_t::STATE_RUNNING;
    })) << name;
  }
  std::unique_ptr<TestProcess> camera = feed(test);
  EXPECT_TRUE(clouds.WaitForCount(frames, 60.0)) << camera->output() << segmenter.output();
  EXPECT_TRUE(features.WaitForCount(frames, 60.0)) << camera->output() << tracker.output();
  for (TestProcess* p : {camera.get(), &segmenter, &tracker}) EXPECT_EQ(p->Stop(), 0) << p->output();
  Outputs out;
  for (const point_cloud_t& c : clouds.messages()) out.clouds[c.source_utime] = c;
  for (const feature_points_t& f : features.messages()) out.features[f.source_utime] = f;
  return out;
}

TEST(FilesBackend, RecordedSimFramesGiveTheSameCloudsAndFeaturesAsLive) {
  TempDir dir;
  const std::string log_path = dir.File("session.images.lcmlog");
  // 1. Live: the sim camera at 10 Hz (every frame processed), its frames recorded.
  const std::string live_url = UniqueLcmUrl();
  std::unique_ptr<RawCollector> recorded;
  std::unique_ptr<TestNode> images;
  std::unique_ptr<LcmNode::ReceiveScope> receiving;
  std::unique_ptr<TruthPublisher> truth;
  const Outputs live = RunPerception(live_url, dir, 20, [&](TestNode& test) {
    images = std::make_unique<TestNode>(ImageLcmUrl(live_url));
    recorded = std::make_unique<RawCollector>(images->node, "CAMERA_RGBD");
    receiving = std::make_unique<LcmNode::ReceiveScope>(images->node);
    truth = std::make_unique<TruthPublisher>(test.node, TestScene());
    const std::string cfg = WriteFile(dir.File("live.yaml"), "rate: 10\n");
    return std::make_unique<TestProcess>(
        std::vector<std::string>{BinaryPath("femservo_camera_capture"), "--config", cfg, "--lcm-url", live_url});
  });
  truth.reset();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  receiving.reset();
  {
    lcm::LogFile log(log_path, "w");
    int64_t n = 0;
    for (RawCollector::Message& m : recorded->messages()) {
      lcm::LogEvent ev{n++, 1'700'000'000'000'000 + n, m.channel, static_cast<int32_t>(m.data.size()), m.data.data()};
      log.writeEvent(&ev);
    }
    ASSERT_GE(n, 20);
  }
  // 2. Exported as a TUM RGB-D sequence.
  TestProcess exporter({BinaryPath("femservo"), "export-frames", log_path, dir.File("seq")});
  ASSERT_EQ(exporter.Wait(60.0), 0) << exporter.output();
  // 3. Played back by the files backend into fresh processes.
  const std::string replay_url = UniqueLcmUrl();
  const Outputs replayed = RunPerception(replay_url, dir, 15, [&](TestNode&) {
    const std::string cfg = WriteFile(dir.File("files.yaml"),
                                      "backend: files\nrate: 10\nfiles: {dir: " + dir.File("seq") + ", pace: rate}\n");
    return std::make_unique<TestProcess>(
        std::vector<std::string>{BinaryPath("femservo_camera_capture"), "--config", cfg, "--lcm-url", replay_url});
  });

  // Frames either run skipped (a busy process takes the newest frame) are not compared.
  int clouds = 0, features = 0;
  for (const auto& [utime, c] : replayed.clouds) {
    auto it = live.clouds.find(utime);
    if (it == live.clouds.end()) continue;
    EXPECT_GT(c.n, 500) << utime;  // the sphere, not an empty cloud
    EXPECT_EQ(c.n, it->second.n) << utime;
    EXPECT_EQ(c.xyz, it->second.xyz) << utime;
    ++clouds;
  }
  for (const auto& [utime, f] : replayed.features) {
    auto it = live.features.find(utime);
    if (it == live.features.end()) continue;
    EXPECT_TRUE(f.n == 5 && f.valid[0] && f.valid[1]) << utime;  // tags seen, not an empty set
    EXPECT_EQ(f.ids, it->second.ids) << utime;
    EXPECT_EQ(f.valid, it->second.valid) << utime;
    EXPECT_EQ(f.p_C, it->second.p_C) << utime;
    EXPECT_EQ(f.quality, it->second.quality) << utime;
    ++features;
  }
  std::printf("%d of %zu replayed clouds and %d of %zu feature sets were of frames processed live too: compared\n",
              clouds, replayed.clouds.size(), features, replayed.features.size());
  EXPECT_GE(clouds, 15);
  EXPECT_GE(features, 15);
}

}  // namespace
}  // namespace femservo::testing

#pragma once
/// @file
/// Shared pieces of the perception process tests: the test scene, a fake
/// SIM_OBJECT_TRUTH publisher, config files.

#include <atomic>
#include <fstream>
#include <string>
#include <thread>

#include "perception/sample_scenes.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/clock.h"
#include "procs/runtime/lcm_node.h"
#include "procs/translators/truth_translator.h"

namespace femservo::testing {

inline const std::vector<int> kMarkerIds = {0, 5, 12, 23, 42};

/// A 12 cm sphere 0.6 m in front of the camera with five 3 cm tags facing it.
inline perception::SceneTruth TestScene() {
  return perception::MakeSphereScene({0.01, 0.02, 0.72}, 0.12,
                                     {{0, 0, -1}, {0.45, 0, -1}, {-0.45, 0, -1}, {0, 0.45, -1}, {0, -0.45, -1}},
                                     kMarkerIds, 0.03, 32, 64);
}

/// Publishes `scene` on SIM_OBJECT_TRUTH every `period` s until destroyed.
class TruthPublisher {
 public:
  TruthPublisher(LcmNode& node, const perception::SceneTruth& scene, double period = 0.1)
      : node_(node), msg_(SceneTruthToMessage(scene, 0, 0)), thread_([this, period] {
          while (!stop_.load()) {
            msg_.header.utime = WallUtime();
            node_.Publish(channels::kSimObjectTruth, msg_);
            ++msg_.header.seq;
            std::this_thread::sleep_for(std::chrono::duration<double>(period));
          }
        }) {}
  ~TruthPublisher() {
    stop_.store(true);
    thread_.join();
  }

 private:
  LcmNode& node_;
  sim_object_truth_t msg_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

inline std::string WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

}  // namespace femservo::testing

/// femservo_marker_tracker: CAMERA_RGBD -> FEATURE_POINTS: AprilTag 36h11
/// centres in C from depth (or the tag pose when depth is missing); every
/// expected id in every message, invalid when not measured.
#include "femservo/heartbeat_t.hpp"
#include "procs/marker_tracker/marker_tracker_config.h"
#include "procs/perception_lcm/library_threads.h"
#include "procs/perception_lcm/rgbd_frame_queue.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/lcm_url.h"
#include "procs/runtime/process_main.h"
#include "procs/translators/feature_translator.h"

namespace femservo {
namespace {

class MarkerTrackerProcess : public ProcessParts {
 public:
  MarkerTrackerProcess(const MarkerTrackerConfig& config, ProcessContext& ctx)
      : ctx_(ctx),
        tracker_(config.options),
        images_(ctx.args.image_lcm_url, ctx.health),
        frames_(images_, ctx.health) {}
  std::vector<LcmNode*> ExtraNodes() override { return {&images_}; }
  int Run() override {
    ctx_.health.state.store(heartbeat_t::STATE_RUNNING);
    int64_t seq = 0;
    while (!ctx_.stop.stop_requested()) {
      std::optional<perception::RgbdImage> image = frames_.Next(ctx_.stop, 0.1);
      if (!image) continue;
      ctx_.node.Publish(channels::kFeaturePoints, FeaturesToMessage(tracker_.Track(*image), *image, seq++));
    }
    return 0;
  }

 private:
  ProcessContext& ctx_;
  perception::AprilTagTracker tracker_;
  LcmNode images_;
  RgbdFrameQueue frames_;  // its handler is on images_
};

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  femservo::StopLibraryThreads();
  return femservo::RunProcess<femservo::MarkerTrackerConfig>(
      argc, argv, "marker_tracker", nullptr,
      [](const femservo::MarkerTrackerConfig& config, femservo::ProcessContext& ctx) {
        return std::make_unique<femservo::MarkerTrackerProcess>(config, ctx);
      });
}

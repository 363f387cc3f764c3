/// femservo_marker_tracker: CAMERA_RGBD -> FEATURE_POINTS: AprilTag 36h11
/// centres in C from depth (or the tag pose when depth is missing); every
/// expected id in every message, invalid when not measured.
#include "femservo/heartbeat_t.hpp"
#include "procs/marker_tracker/marker_tracker_config.h"
#include "procs/perception_lcm/feature_translator.h"
#include "procs/perception_lcm/rgbd_frame_queue.h"
#include "procs/perception_lcm/library_threads.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/lcm_url.h"
#include "procs/runtime/process_main.h"

namespace femservo {
namespace {

int DoMain(ProcessContext& ctx) {
  const MarkerTrackerConfig cfg = LoadConfig<MarkerTrackerConfig>(ctx.args.config_path);
  perception::AprilTagTracker tracker(cfg.options);
  LcmNode images(ImageLcmUrl(ctx.node.url()), ctx.health);
  RgbdFrameQueue frames(images, ctx.health);
  // Stops before `frames` (whose handler it runs) dies, also when an exception unwinds.
  const LcmNode::ReceiveScope receiving_images = images.StartReceiving();
  ctx.node.Start();
  ctx.heartbeat.Start();
  ctx.health.state.store(heartbeat_t::STATE_RUNNING);
  int64_t seq = 0;
  while (!ctx.stop.stop_requested()) {
    std::optional<perception::RgbdImage> image = frames.Next(ctx.stop, 0.1);
    if (!image) continue;
    ctx.node.Publish(channels::kFeaturePoints, FeaturesToMessage(tracker.Track(*image), *image, seq++));
  }
  return 0;
}

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  femservo::StopLibraryThreads();
  return femservo::RunProcess(argc, argv, "marker_tracker", nullptr, femservo::DoMain);
}

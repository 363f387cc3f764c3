/// femservo_segmenter: CAMERA_RGBD -> OBJECT_CLOUD (paper III-B): HSV
/// threshold, morphology, valid depth, back-projection into C, statistical
/// outlier removal on the pixel grid, voxel grid. With --calibrate it
/// proposes the thresholds from a sample frame instead (see
/// threshold_calibration.h).
#include <filesystem>

#include "femservo/heartbeat_t.hpp"
#include "perception/cloud_filter.h"
#include "procs/perception_lcm/cloud_translator.h"
#include "procs/perception_lcm/rgbd_frame_queue.h"
#include "procs/perception_lcm/library_threads.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/lcm_url.h"
#include "procs/runtime/process_main.h"
#include "procs/segmenter/segmenter_config.h"
#include "procs/segmenter/threshold_calibration.h"

namespace femservo {
namespace {

struct Options {
  std::string calibrate, roi, write, pcd_dir;
};

int DoMain(ProcessContext& ctx, const Options& opt) {
  if (!opt.calibrate.empty()) return RunThresholdCalibration(opt.calibrate, opt.roi, opt.write);
  SegmenterConfig cfg = LoadConfig<SegmenterConfig>(ctx.args.config_path);
  if (!opt.pcd_dir.empty()) cfg.pcd_dir = opt.pcd_dir;
  if (!cfg.pcd_dir.empty()) std::filesystem::create_directories(cfg.pcd_dir);
  perception::ColorSegmenter segmenter(cfg.options);
  LcmNode images(ImageLcmUrl(ctx.node.url()), ctx.health);
  RgbdFrameQueue frames(images, ctx.health);
  // Stops before `frames` (whose handler it runs) dies, also when an exception unwinds.
  const LcmNode::ReceiveScope receiving_images = images.StartReceiving();
  ctx.node.Start();
  ctx.heartbeat.Start();
  ctx.health.state.store(heartbeat_t::STATE_RUNNING);
  int64_t seq = 0;
  log::RateLimiter pcd_errors(5.0);
  while (!ctx.stop.stop_requested()) {
    std::optional<perception::RgbdImage> image = frames.Next(ctx.stop, 0.1);
    if (!image) continue;
    const perception::SegmentedCloud cloud = segmenter.Segment(*image);
    ctx.node.Publish(channels::kObjectCloud, CloudToMessage(cloud.points_C, *image, seq));
    if (!cfg.pcd_dir.empty() && seq % cfg.pcd_every == 0) {
      const std::string path = cfg.pcd_dir + "/cloud_" + std::to_string(image->seq) + ".pcd";
      try {
        perception::SavePcd(path, cloud.points_C);
      } catch (const std::exception& e) {
        if (pcd_errors.Allow()) spdlog::warn("{}", e.what());
      }
    }
    ++seq;
  }
  return 0;
}

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  femservo::StopLibraryThreads();
  femservo::Options opt;
  return femservo::RunProcess(
      argc, argv, "segmenter",
      [&opt](CLI::App& app) {
        app.add_option("--calibrate", opt.calibrate, "propose HSV thresholds from this colour image (PNG/JPEG) and exit");
        app.add_option("--roi", opt.roi, "with --calibrate: region on the object, x,y,w,h in px");
        app.add_option("--write", opt.write, "with --calibrate: write the thresholds (key hsv) into this YAML file");
        app.add_option("--pcd-dir", opt.pcd_dir, "write each OBJECT_CLOUD as a .pcd file in this folder");
      },
      [&opt](femservo::ProcessContext& ctx) { return femservo::DoMain(ctx, opt); });
}

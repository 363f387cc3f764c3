/// femservo_segmenter: CAMERA_RGBD -> OBJECT_CLOUD (paper III-B): HSV
/// threshold, morphology, valid depth, back-projection into C, statistical
/// outlier removal on the pixel grid, voxel grid. With --calibrate it
/// proposes the thresholds from a sample frame instead (see
/// threshold_calibration.h).
#include <filesystem>

#include "femservo/heartbeat_t.hpp"
#include "perception/cloud_filter.h"
#include "procs/perception_lcm/library_threads.h"
#include "procs/perception_lcm/rgbd_frame_queue.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/lcm_url.h"
#include "procs/runtime/process_main.h"
#include "procs/segmenter/segmenter_config.h"
#include "procs/segmenter/threshold_calibration.h"
#include "procs/translators/cloud_translator.h"

namespace femservo {
namespace {

struct Options {
  std::string calibrate, roi, write, pcd_dir;
};

/// --calibrate: proposes thresholds from an image, no LCM traffic.
class CalibrationRun : public ProcessParts {
 public:
  explicit CalibrationRun(const Options& opt) : opt_(opt) {}
  int Run() override { return RunThresholdCalibration(opt_.calibrate, opt_.roi, opt_.write); }

 private:
  const Options opt_;
};

class SegmenterProcess : public ProcessParts {
 public:
  SegmenterProcess(SegmenterConfig config, const Options& opt, ProcessContext& ctx)
      : cfg_(WithPcdDir(std::move(config), opt.pcd_dir)),
        ctx_(ctx),
        segmenter_(cfg_.options),
        images_(ctx.args.image_lcm_url, ctx.health),
        frames_(images_, ctx.health) {
    if (!cfg_.pcd_dir.empty()) std::filesystem::create_directories(cfg_.pcd_dir);
  }
  std::vector<LcmNode*> ExtraNodes() override { return {&images_}; }
  int Run() override {
    ctx_.health.state.store(heartbeat_t::STATE_RUNNING);
    int64_t seq = 0;
    log::RateLimiter pcd_errors(5.0);
    while (!ctx_.stop.stop_requested()) {
      std::optional<perception::RgbdImage> image = frames_.Next(ctx_.stop, 0.1);
      if (!image) continue;
      const perception::SegmentedCloud cloud = segmenter_.Segment(*image);
      ctx_.node.Publish(channels::kObjectCloud, CloudToMessage(cloud.points_C, *image, seq));
      if (!cfg_.pcd_dir.empty() && seq % cfg_.pcd_every == 0) {
        const std::string path = cfg_.pcd_dir + "/cloud_" + std::to_string(image->seq) + ".pcd";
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

 private:
  static SegmenterConfig WithPcdDir(SegmenterConfig c, const std::string& pcd_dir) {
    if (!pcd_dir.empty()) c.pcd_dir = pcd_dir;  // --pcd-dir overrides the config
    return c;
  }
  const SegmenterConfig cfg_;
  ProcessContext& ctx_;
  perception::ColorSegmenter segmenter_;
  LcmNode images_;
  RgbdFrameQueue frames_;  // its handler is on images_
};

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  femservo::StopLibraryThreads();
  femservo::Options opt;
  return femservo::RunProcess<femservo::SegmenterConfig>(
      argc, argv, "segmenter",
      [&opt](CLI::App& app) {
        app.add_option("--calibrate", opt.calibrate, "propose HSV thresholds from this colour image (PNG/JPEG) and exit");
        app.add_option("--roi", opt.roi, "with --calibrate: region on the object, x,y,w,h in px");
        app.add_option("--write", opt.write, "with --calibrate: write the thresholds (key hsv) into this YAML file");
        app.add_option("--pcd-dir", opt.pcd_dir, "write each OBJECT_CLOUD as a .pcd file in this folder");
      },
      [&opt](const femservo::SegmenterConfig& config,
             femservo::ProcessContext& ctx) -> std::unique_ptr<femservo::ProcessParts> {
        if (!opt.calibrate.empty()) return std::make_unique<femservo::CalibrationRun>(opt);
        return std::make_unique<femservo::SegmenterProcess>(config, opt, ctx);
      });
}

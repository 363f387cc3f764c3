#include "procs/camera_capture/camera_process.h"

#include <random>

#include "femservo/heartbeat_t.hpp"
#include "procs/camera_capture/depth_range_check.h"
#include "procs/perception_lcm/library_threads.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/lcm_url.h"
#include "procs/runtime/logging.h"
#include "procs/runtime/process_main.h"

namespace femservo {
namespace {

class CameraProcess : public ProcessParts {
 public:
  CameraProcess(const CameraCaptureConfig& config, ProcessContext& ctx)
      : cfg_(config),
        ctx_(ctx),
        encoding_(config.encoding()),
        images_(ctx.args.image_lcm_url, ctx.health),
        source_(MakeRgbdSource(config, ctx.node, ctx.sim_clock != nullptr)),
        rng_(config.sim.camera.seed + 1),
        jitter_(0.0, config.sim.exposure_time_jitter),
        loop_(ctx.clock, 1.0 / config.rate, ctx.stop) {}
  LoopStats* Stats() override { return &loop_.stats(); }
  int Run() override {
    ctx_.health.state.store(heartbeat_t::STATE_RUNNING);
    int64_t seq = 0;
    loop_.Run([&](int64_t now_utime, double) {
      std::optional<perception::RgbdImage> image = source_->Grab(seq, now_utime);
      if (image) image = CheckRange(std::move(*image));
      Report();
      if (!image) return;
      // The source stamps the frame (a device its exposure, the sim its
      // truth's time); the jitter models an error of that stamp.
      if (cfg_.sim.exposure_time_jitter > 0.0) image->utime += static_cast<int64_t>(1e6 * jitter_(rng_));
      ++seq;
      if (cfg_.sim.drop_probability > 0.0 && uniform_(rng_) < cfg_.sim.drop_probability) {
        ctx_.health.dropped.fetch_add(1);  // a frame the camera lost: its seq is skipped
        return;
      }
      images_.Publish(channels::kCameraRgbd, RgbdImageToMessage(*image, encoding_));  // counted by the node
    });
    return 0;
  }

 private:
  // A frame whose depths do not fit the working range is refused: most
  // likely its depth_scale is wrong, and every point would be off by the
  // same factor.
  std::optional<perception::RgbdImage> CheckRange(perception::RgbdImage image) {
    range_problem_ = CheckDepthRange(image.depth, image.depth_scale, cfg_.min_depth, cfg_.max_depth).value_or("");
    if (range_problem_.empty()) return image;
    ctx_.health.rejected.fetch_add(1);
    int64_t suppressed = 0;
    if (range_log_.Allow(&suppressed)) spdlog::warn("frame rejected: {} ({} more)", range_problem_, suppressed);
    return std::nullopt;
  }
  // The source's counts and problem into HEARTBEAT: degraded while it has one.
  void Report() {
    const SourceStatus s = source_->status();
    ctx_.health.dropped.fetch_add(s.dropped - reported_.dropped);
    ctx_.health.rejected.fetch_add(s.rejected - reported_.rejected);
    const std::string problem = !s.problem.empty() ? s.problem : range_problem_;
    if (problem != reported_.problem) {
      ctx_.health.SetDetail(problem);
      ctx_.health.state.store(problem.empty() ? heartbeat_t::STATE_RUNNING : heartbeat_t::STATE_DEGRADED);
    }
    reported_ = {problem, s.dropped, s.rejected};
  }

  const CameraCaptureConfig cfg_;
  ProcessContext& ctx_;
  const RgbdEncoding encoding_;
  LcmNode images_;                      // publishes only
  std::unique_ptr<RgbdSource> source_;  // the sim's handler (SIM_OBJECT_TRUTH) is on ctx.node
  SourceStatus reported_;
  std::string range_problem_;
  log::RateLimiter range_log_{5.0};
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::normal_distribution<double> jitter_;
  FixedRateLoop loop_;
};

}  // namespace

int CameraCaptureMain(int argc, char** argv) {
  StopLibraryThreads();
  auto loop = std::make_shared<bool>(false);
  return RunProcess<CameraCaptureConfig>(
      argc, argv, "camera_capture",
      [loop](CLI::App& app) { app.add_flag("--loop", *loop, "backend files: play the sequence again after its end"); },
      [loop](const CameraCaptureConfig& config, ProcessContext& ctx) {
        CameraCaptureConfig c = config;
        c.files.loop = c.files.loop || *loop;
        return std::make_unique<CameraProcess>(c, ctx);
      });
}

}  // namespace femservo

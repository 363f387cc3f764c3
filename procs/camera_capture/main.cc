/// femservo_camera_capture: publishes CAMERA_RGBD (colour + aligned depth) on
/// the image URL, from the simulated camera (renders SIM_OBJECT_TRUTH) or a
/// RealSense. Replaying a recorded log (femservo replay) stands in for any camera.
#include <memory>
#include <random>

#include "femservo/heartbeat_t.hpp"
#include "procs/camera_capture/camera_capture_config.h"
#include "procs/camera_capture/sim_rgbd_source.h"
#include "procs/perception_lcm/library_threads.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/lcm_url.h"
#include "procs/runtime/process_main.h"
#ifdef FEMSERVO_HAVE_REALSENSE
#include "procs/camera_capture/realsense_rgbd_source.h"
#endif

namespace femservo {
namespace {

std::unique_ptr<RgbdSource> MakeSource(const CameraCaptureConfig& cfg, LcmNode& node, bool sim_clock) {
  if (sim_clock && cfg.backend != "sim") {
    throw ConfigError("backend", "'" + cfg.backend + "' with --sim-clock: a real camera runs in real time and "
                                 "cannot follow simulated time (use backend: sim, or no --sim-clock)");
  }
  if (cfg.backend == "realsense") {
#ifdef FEMSERVO_HAVE_REALSENSE
    return std::make_unique<RealsenseRgbdSource>(cfg.sim.camera.intrinsics, static_cast<int>(cfg.rate));
#else
    throw ConfigError("backend", "'realsense' is not built in (librealsense2 was not found at build time)");
#endif
  }
  return std::make_unique<SimRgbdSource>(node, cfg.sim.camera, cfg.sim.truth_timeout);
}

class CameraProcess : public ProcessParts {
 public:
  CameraProcess(const CameraCaptureConfig& config, ProcessContext& ctx)
      : cfg_(config),
        ctx_(ctx),
        encoding_(config.encoding()),
        images_(ctx.args.image_lcm_url, ctx.health),
        source_(MakeSource(config, ctx.node, ctx.sim_clock != nullptr)),
        rng_(config.sim.camera.seed + 1),
        jitter_(0.0, config.sim.exposure_time_jitter),
        loop_(ctx.clock, 1.0 / config.rate, ctx.stop) {}
  LoopStats* Stats() override { return &loop_.stats(); }
  int Run() override {
    ctx_.health.state.store(heartbeat_t::STATE_RUNNING);
    int64_t seq = 0;
    loop_.Run([&](int64_t now_utime, double) {
      // The source stamps the frame (a device its exposure, the sim its
      // truth's time); the jitter models an error of that stamp.
      const int64_t stamp_error = cfg_.sim.exposure_time_jitter > 0.0 ? static_cast<int64_t>(1e6 * jitter_(rng_)) : 0;
      std::optional<perception::RgbdImage> image = source_->Grab(seq, now_utime);
      if (!image) return;
      image->utime += stamp_error;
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
  const CameraCaptureConfig cfg_;
  ProcessContext& ctx_;
  const RgbdEncoding encoding_;
  LcmNode images_;                      // publishes only
  std::unique_ptr<RgbdSource> source_;  // its handler (SIM_OBJECT_TRUTH) is on ctx.node
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::normal_distribution<double> jitter_;
  FixedRateLoop loop_;
};

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  femservo::StopLibraryThreads();
  return femservo::RunProcess<femservo::CameraCaptureConfig>(
      argc, argv, "camera_capture", nullptr,
      [](const femservo::CameraCaptureConfig& config, femservo::ProcessContext& ctx) {
        return std::make_unique<femservo::CameraProcess>(config, ctx);
      });
}

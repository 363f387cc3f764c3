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
    return std::make_unique<RealsenseRgbdSource>(cfg.sim.intrinsics, static_cast<int>(cfg.rate));
#else
    throw ConfigError("backend", "'realsense' is not built in (librealsense2 was not found at build time)");
#endif
  }
  return std::make_unique<SimRgbdSource>(node, cfg.sim, cfg.truth_timeout);
}

int DoMain(ProcessContext& ctx) {
  const CameraCaptureConfig cfg = LoadConfig<CameraCaptureConfig>(ctx.args.config_path);
  const RgbdEncoding encoding = cfg.encoding();
  LcmNode images(ImageLcmUrl(ctx.node.url()), ctx.health);
  std::unique_ptr<RgbdSource> source = MakeSource(cfg, ctx.node, ctx.sim_clock != nullptr);
  // Stops before `source` (whose handler it runs) dies, on every path out.
  const LcmNode::ReceiveScope receiving = ctx.node.StartReceiving();
  ctx.heartbeat.Start();
  ctx.health.state.store(heartbeat_t::STATE_RUNNING);

  std::mt19937 rng(cfg.sim.seed + 1);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, cfg.exposure_time_jitter);
  FixedRateLoop loop(ctx.clock, 1.0 / cfg.rate, ctx.stop);
  const HeartbeatPublisher::Reporting reporting = ctx.heartbeat.Report(loop.stats());  // cleared before the loop goes
  int64_t seq = 0;
  loop.Run([&](int64_t now_utime, double) {
    // The source stamps the frame (a device its exposure, the sim its
    // truth's time); the jitter models an error of that stamp.
    const int64_t stamp_error = cfg.exposure_time_jitter > 0.0 ? static_cast<int64_t>(1e6 * jitter(rng)) : 0;
    std::optional<perception::RgbdImage> image = source->Grab(seq, now_utime);
    if (!image) return;
    image->utime += stamp_error;
    ++seq;
    if (cfg.drop_probability > 0.0 && uniform(rng) < cfg.drop_probability) {
      ctx.health.dropped.fetch_add(1);  // a frame the camera lost: its seq is skipped
      return;
    }
    images.Publish(channels::kCameraRgbd, EncodeRgbdFrame(*image, encoding));  // counted by the node
  });
  return 0;
}

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  femservo::StopLibraryThreads();
  return femservo::RunProcess(argc, argv, "camera_capture", nullptr, femservo::DoMain);
}

// MakeRgbdSource (camera_process.h): compiled into each binary, with
// FEMSERVO_HAVE_REALSENSE where a realsense backend is linked.
#include <cmath>

#include "procs/camera_capture/camera_process.h"
#include "procs/camera_capture/files_rgbd_source.h"
#include "procs/camera_capture/sim_rgbd_source.h"
#ifdef FEMSERVO_HAVE_REALSENSE
#include "procs/camera_capture/realsense_rgbd_source.h"
#endif

namespace femservo {

std::unique_ptr<RgbdSource> MakeRgbdSource(const CameraCaptureConfig& cfg, LcmNode& node, bool sim_clock) {
  if (sim_clock && cfg.backend != "sim") {
    throw ConfigError("backend", "'" + cfg.backend +
                                     "' with --sim-clock: a real camera or a recording runs in real "
                                     "time and cannot follow simulated time (use backend: sim, or no --sim-clock)");
  }
  if (cfg.backend == "realsense") {
#ifdef FEMSERVO_HAVE_REALSENSE
    const perception::CameraIntrinsics& k = cfg.sim.camera.intrinsics;
    return std::make_unique<RealsenseRgbdSource>(cfg.realsense, k.width_px, k.height_px,
                                                 static_cast<int>(std::lround(cfg.rate)));
#else
    throw ConfigError("backend", "'realsense' is not built in (librealsense2 was not found at build time)");
#endif
  }
  if (cfg.backend == "files") return std::make_unique<FilesRgbdSource>(cfg.files, cfg.rate);
  return std::make_unique<SimRgbdSource>(node, cfg.sim.camera, cfg.sim.truth_timeout);
}

}  // namespace femservo

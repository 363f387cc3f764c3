#pragma once
/// @file
/// The camera_capture process: publishes CAMERA_RGBD (colour + aligned
/// depth) on the image URL from one RgbdSource, and reports the source's
/// health in HEARTBEAT (degraded, with the reason, while it gives no good
/// frames).

#include <memory>

#include "procs/camera_capture/camera_capture_config.h"
#include "procs/camera_capture/rgbd_source.h"
#include "procs/runtime/lcm_node.h"

namespace femservo {

/// The source the config names. Defined in source_factory.cc, compiled into
/// each binary, so the realsense backend is linked only where it is built
/// (the real library, or the stand-in for tests). Throws ConfigError for a
/// backend not built in, or a real backend with --sim-clock.
std::unique_ptr<RgbdSource> MakeRgbdSource(const CameraCaptureConfig& config, LcmNode& node, bool sim_clock);

/// main() of femservo_camera_capture (RunProcess, plus --loop).
int CameraCaptureMain(int argc, char** argv);

}  // namespace femservo

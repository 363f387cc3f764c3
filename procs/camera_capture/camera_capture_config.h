#pragma once
/// @file
/// Config of femservo_camera_capture (YAML; every key optional;
/// `femservo_camera_capture --print-config` prints them all with their
/// defaults, docs and bounds).

#include <string>

#include "common/name_value.h"
#include "perception/sim_camera.h"
#include "procs/camera_capture/files_options.h"
#include "procs/camera_capture/realsense_options.h"
#include "procs/runtime/config_archive.h"
#include "procs/translators/rgbd_frame_translator.h"

namespace femservo {

/// The simulated camera: its rendering, and the faults of a real one.
struct SimCaptureConfig {
  perception::SimCameraOptions camera;  ///< intrinsics and depth_scale: the camera's keys
  double exposure_time_jitter = 0.0;
  double drop_probability = 0.0;
  double truth_timeout = 1.0;

  template <class Archive>
  void Serialize(Archive* a) {
    camera.Serialize(a);
    a->Visit(FEMSERVO_NVP(exposure_time_jitter).Doc("s, std of an error added to each frame's stamp").Range(0.0, 0.01));
    a->Visit(FEMSERVO_NVP(drop_probability).Doc("frames the camera loses (seq still advances)").Range(0.0, 1.0));
    a->Visit(FEMSERVO_NVP(truth_timeout)
                 .Doc("s: no frame from an older SIM_OBJECT_TRUTH (0: never stale)")
                 .Range(0.0, 3600.0));
  }
};

struct CameraCaptureConfig {
  std::string backend = "sim";
  double rate = 30.0;
  std::string color_encoding = "raw";
  std::string depth_encoding = "raw";
  int jpeg_quality = 90;
  int png_compression = 1;
  double min_depth = 0.1;
  double max_depth = 3.0;
  SimCaptureConfig sim;
  RealsenseOptions realsense;
  FilesOptions files;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(backend)
                 .Doc("sim: renders SIM_OBJECT_TRUTH; realsense: a D400 camera (built with librealsense2); files: a "
                      "recorded sequence")
                 .OneOf({"sim", "realsense", "files"}));
    a->Visit(FEMSERVO_NVP(rate).Doc("Hz, frames per second").Range(1.0, 120.0));
    a->Visit(FEMSERVO_NVP_AS("intrinsics", sim.camera.intrinsics)
                 .Doc("px, the colour camera's (depth is aligned to it); realsense: its size is requested and the "
                      "device's own intrinsics are published; files: the sequence's camera.yaml is used"));
    a->Visit(FEMSERVO_NVP_AS("depth_scale", sim.camera.depth_scale).Doc("m per depth unit (sim)").Range(1e-5, 0.01));
    a->Visit(FEMSERVO_NVP(min_depth).Doc("m, the near end of the working range").Range(0.0, 100.0));
    a->Visit(FEMSERVO_NVP(max_depth)
                 .Doc("m, the far end: a frame whose median depth is outside [min_depth, max_depth] is rejected, "
                      "counted, and HEARTBEAT says which depth_scale would fit (a wrong scale)")
                 .Range(0.01, 100.0));
    a->Check(min_depth < max_depth, "max_depth", "must be above min_depth");
    a->Visit(FEMSERVO_NVP(color_encoding).OneOf({"raw", "jpeg"}));
    a->Visit(FEMSERVO_NVP(depth_encoding).OneOf({"raw", "png"}));
    a->Visit(FEMSERVO_NVP(jpeg_quality).Range(1, 100));
    a->Visit(FEMSERVO_NVP(png_compression).Range(0, 9));
    a->Visit(FEMSERVO_NVP(sim).Doc("the simulated camera (backend sim)"));
    a->Visit(FEMSERVO_NVP(realsense).Doc("the RealSense (backend realsense)"));
    a->Visit(FEMSERVO_NVP(files).Doc("the recorded sequence (backend files)"));
    a->Check(backend != "files" || !files.dir.empty(), "files", "backend files needs files.dir, the sequence's folder");
  }
  RgbdEncoding encoding() const;
};

}  // namespace femservo

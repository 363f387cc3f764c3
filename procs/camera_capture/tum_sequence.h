#pragma once
/// @file
/// A recorded RGB-D sequence on disk in the TUM RGB-D layout
/// (vision.in.tum.de/data/datasets/rgbd-dataset/file_formats), as the
/// `files` backend plays it and `femservo export-frames` writes it:
///
///   DIR/rgb/<stamp>.png      colour, 8-bit (RGB, grey or RGBA)
///   DIR/depth/<stamp>.png    depth, 16-bit single channel, units of depth_scale
///                            (or 32-bit float TIFF in m, NaN = no measurement)
///   DIR/rgb.txt, depth.txt   "stamp path" per line, '#' comments
///   DIR/associations.txt     optional: "stamp rgb/x.png stamp depth/y.png" per line
///   DIR/camera.yaml          the colour camera: intrinsics (px) and depth_scale (m per unit);
///                            for depth not registered to colour, the depth camera's too
///
/// Stamps are seconds with up to 6 decimals ("1305031102.175304"), read
/// exactly into microseconds. Depth is registered to colour (one pixel grid,
/// the colour intrinsics: as the TUM sequences and librealsense's align give
/// it) unless camera.yaml says `depth_registered: false` and gives the depth
/// camera's `depth_intrinsics` and its pose `X_CD` in the colour camera;
/// then each frame's depth is registered as it is loaded.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <memory>

#include <Eigen/Geometry>

#include "common/name_value.h"
#include "perception/camera_intrinsics.h"
#include "perception/depth_registration.h"
#include "perception/rgbd_image.h"

namespace femservo {

/// A sequence that cannot be read, or one frame of it: the message names the
/// file (and line) and what is wrong.
class SequenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// DIR/camera.yaml.
struct SequenceCamera {
  perception::CameraIntrinsics intrinsics;
  double depth_scale = 0.0002;  ///< m per depth unit (TUM: 1/5000)
  /// The convention of intrinsics' cx_px, cy_px as written: "integer" =
  /// femservo's (pixel (i, j) has its centre at (i, j), as OpenCV and
  /// librealsense), "half" = the AprilTag/OpenGL one (centre at i + 0.5),
  /// converted to femservo's when read, so nobody passes cx - 0.5 by hand.
  std::string pixel_centre = "integer";
  bool depth_registered = true;                            ///< depth images on the colour grid already
  perception::CameraIntrinsics depth_intrinsics;           ///< the depth camera's, when not registered
  Eigen::Isometry3d X_CD = Eigen::Isometry3d::Identity();  ///< the depth camera in the colour one, when not registered

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(intrinsics).Doc("px, the colour camera's; depth is registered to it").Required());
    a->Visit(
        FEMSERVO_NVP(depth_scale).Doc("m per unit of the 16-bit depth PNGs (TUM: 0.0002)").Range(1e-6, 1.0).Required());
    a->Visit(FEMSERVO_NVP(pixel_centre)
                 .Doc("where cx_px, cy_px put pixel (i, j)'s centre: integer (i, j), as OpenCV and librealsense; "
                      "half (i + 0.5, j + 0.5), as AprilTag and OpenGL")
                 .OneOf({"integer", "half"}));
    a->Visit(FEMSERVO_NVP(depth_registered)
                 .Doc("depth images are on the colour camera's grid (false: give depth_intrinsics and X_CD)"));
    a->Visit(FEMSERVO_NVP(depth_intrinsics).Doc("px, the depth camera's (depth_registered false; same pixel_centre)"));
    a->Visit(FEMSERVO_NVP(X_CD).Doc("the depth camera's pose in the colour camera (depth_registered false)"));
  }
};

struct SequenceFrame {
  int64_t utime = 0;       ///< the colour image's stamp, us
  std::string color_path;  ///< relative to the sequence's folder
  std::string depth_path;
};

struct TumSequence {
  std::string dir;
  SequenceCamera camera;
  std::vector<SequenceFrame> frames;  ///< in stamp order
  /// Made by ReadTumSequence when depth is not registered.
  std::shared_ptr<const perception::DepthRegistration> registration;
};

/// Reads camera.yaml and the frame list: associations.txt when present,
/// else rgb.txt and depth.txt, each colour image with the depth image
/// nearest in time within `max_difference` s (TUM's associate.py). Throws
/// SequenceError (a missing or malformed file, naming file:line; no frame)
/// and ConfigError (camera.yaml's keys). The camera comes back in femservo's
/// pixel-centre convention (pixel_centre "integer").
TumSequence ReadTumSequence(const std::string& dir, double max_difference = 0.02);

/// Loads frame `i` (utime and intrinsics set, seq 0). Grey and RGBA colour
/// become RGB; float depth in m becomes units of depth_scale (NaN, inf,
/// <= 0 and beyond 65535 units: no measurement); unregistered depth is
/// registered onto the colour grid. Throws SequenceError naming the file:
/// missing, undecodable, not its camera's size, 8-bit or multi-channel
/// depth, 16-bit colour.
perception::RgbdImage LoadTumFrame(const TumSequence& seq, size_t i);

/// "1305031102.175304" from 1305031102175304 us (always 6 decimals).
std::string FormatStamp(int64_t utime);
/// The inverse, exact; nullopt-like failure as SequenceError naming `where`.
int64_t ParseStamp(const std::string& text, const std::string& where);

}  // namespace femservo

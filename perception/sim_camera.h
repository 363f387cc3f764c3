#pragma once
/// @file
/// The simulated RGB-D camera: renders a SceneTruth as a D435-like colour
/// image and aligned depth image, through the lens its intrinsics declare.

#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "common/name_value.h"
#include "perception/camera_intrinsics.h"
#include "perception/depth_noise_model.h"
#include "perception/rgbd_image.h"
#include "perception/scene_truth.h"
#include "perception/zbuffer_rasterizer.h"

namespace femservo::perception {

/// A planar AprilTag with a full pose: frame T has its origin at the tag
/// centre, x to the right and y down of the tag image seen from the front, z
/// into the tag (seen head-on, upright: R_CT = I).
struct TagPlacement {
  int id = 0;
  Eigen::Isometry3d X_CT = Eigen::Isometry3d::Identity();
  double size = 0.03;  ///< m, black border to black border
};

/// The placement of a surface marker: centred at p_CM + offset n_C, facing
/// along the normal, its x axis the camera's x projected on the tangent plane.
TagPlacement PlaceMarkerOnSurface(const MarkerTruth& marker, double size, double offset);

struct SimCameraOptions {
  CameraIntrinsics intrinsics;
  Eigen::Vector3d object_rgb{255.0, 150.0, 30.0};    ///< foam colour, 0..255
  Eigen::Vector3d background_rgb{40.0, 60.0, 90.0};  ///< 0..255
  Eigen::Vector3d light_direction_C{0.3, 0.5, 1.0};  ///< direction the light travels, in C (normalised here)
  double ambient = 0.35;                             ///< [0, 1], the rest is Lambertian
  double color_noise_sigma = 2.0;                    ///< std of the colour noise, grey levels
  double exposure_gain_jitter = 0.0;                 ///< relative std of the brightness per frame
  double marker_offset = 0.0003;                     ///< m, tags drawn this far out along the normal
  double depth_scale = 0.001;                        ///< m per depth unit
  double background_depth = 0.0;                     ///< m, a fronto-parallel wall; 0 = nothing measured
  DepthNoiseOptions depth_noise;
  uint32_t seed = 1;

  /// The rendering's keys; `intrinsics` and `depth_scale` are the camera's,
  /// declared by whoever holds the camera (camera_capture's config).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(object_rgb).Doc("foam colour").Range(0.0, 255.0));
    a->Visit(FEMSERVO_NVP(background_rgb).Range(0.0, 255.0));
    a->Visit(FEMSERVO_NVP(light_direction_C).Doc("direction the light travels, in C").Range(-1e3, 1e3));
    a->Check(light_direction_C.norm() > 0.0, "light_direction_C", "must be non-zero");
    a->Visit(FEMSERVO_NVP(ambient).Doc("the rest is Lambertian").Range(0.0, 1.0));
    a->Visit(FEMSERVO_NVP(color_noise_sigma).Doc("grey levels").Range(0.0, 50.0));
    a->Visit(FEMSERVO_NVP(exposure_gain_jitter).Doc("relative std of the brightness per frame").Range(0.0, 0.5));
    a->Visit(FEMSERVO_NVP(marker_offset).Doc("m, tags drawn this far out along the normal").Range(0.0, 0.01));
    a->Visit(FEMSERVO_NVP(background_depth).Doc("m, a fronto-parallel wall (0: none)").Range(0.0, 20.0));
    a->Visit(FEMSERVO_NVP(depth_noise).Doc("the stereo depth's errors"));
    a->Visit(FEMSERVO_NVP(seed).Range(0, 4294967295.0));
  }
  /// Throws std::invalid_argument naming the bad value.
  void Validate() const;
};

/// Renders scenes. Holds the rasterizer, the noise tables and the tag
/// textures: one instance per camera, reused every frame.
class SimCamera {
 public:
  /// Throws std::invalid_argument for bad options.
  explicit SimCamera(const SimCameraOptions& options);

  /// Renders `scene` (mesh and markers) plus `extra_tags`; stamps the image
  /// with seq and utime. Throws std::invalid_argument when a marker id is
  /// not a 36h11 id. Precondition: scene.Validate() passed.
  RgbdImage Render(const SceneTruth& scene, int64_t seq, int64_t utime,
                   const std::vector<TagPlacement>& extra_tags = {});

  const SimCameraOptions& options() const { return options_; }
  /// The exact (noise-free) depth of the last frame, CV_32FC1, +inf = none;
  /// on the pinhole grid (before the lens, when the intrinsics have one).
  const cv::Mat& true_depth() const { return raster_.depth(); }

 private:
  void DrawTag(const TagPlacement& tag);
  const cv::Mat& Texture(int id);

  SimCameraOptions options_;
  Eigen::Vector3d light_to_C_;  // unit, towards the light
  ZBufferRasterizer raster_;
  DepthNoiseModel noise_;
  std::mt19937 rng_;
  std::vector<int8_t> color_noise_;
  std::map<int, cv::Mat> textures_;
  cv::Mat cos_incidence_;
  cv::Mat lens_map_x_, lens_map_y_;  // distorted pixel -> pinhole pixel; empty without a lens
};

}  // namespace femservo::perception

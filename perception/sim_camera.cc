#include "perception/sim_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "common/field_check.h"
#include "perception/apriltag_texture.h"
#include "perception/pixel_rays.h"

namespace femservo::perception {
namespace {
constexpr size_t kColorNoiseTable = size_t{1} << 18;

void CheckIn(const char* name, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi)) {
    throw std::invalid_argument(std::string(name) + " = " + std::to_string(v) + " outside [" + std::to_string(lo) +
                                ", " + std::to_string(hi) + "]");
  }
}
}  // namespace

TagPlacement PlaceMarkerOnSurface(const MarkerTruth& marker, double size, double offset) {
  const Eigen::Vector3d n = marker.n_C.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - n.x() * n;
  if (x.norm() < 1e-3) x = Eigen::Vector3d::UnitY() - n.y() * n;
  x.normalize();
  const Eigen::Vector3d z = -n;
  const Eigen::Vector3d y = z.cross(x);
  TagPlacement tag;
  tag.id = marker.id;
  tag.size = size;
  tag.X_CT.linear().col(0) = x;
  tag.X_CT.linear().col(1) = y;
  tag.X_CT.linear().col(2) = z;
  tag.X_CT.translation() = marker.p_CM + offset * n;
  return tag;
}

void SimCameraOptions::Validate() const {
  intrinsics.Validate();
  CheckFields(*this);
  CheckIn("depth_scale", depth_scale, 1e-5, 0.01);
}

SimCamera::SimCamera(const SimCameraOptions& options)
    : options_((options.Validate(), options)),
      light_to_C_(-options.light_direction_C.normalized()),
      raster_(options.intrinsics.Pinhole()),
      noise_(options.depth_noise, options.depth_scale, options.seed),
      rng_(options.seed + 7919) {
  color_noise_.resize(kColorNoiseTable);
  std::normal_distribution<double> normal(0.0, options_.color_noise_sigma);
  for (int8_t& v : color_noise_) v = static_cast<int8_t>(std::clamp(std::round(normal(rng_)), -127.0, 127.0));
  cos_incidence_.create(options_.intrinsics.height_px, options_.intrinsics.width_px, CV_32FC1);
  const CameraIntrinsics& k = options_.intrinsics;
  if (k.HasDistortion()) {
    // Where each pixel of the lens' image lies in the pinhole rendering.
    PixelRays rays;
    rays.Update(k);
    lens_map_x_.create(k.height_px, k.width_px, CV_32FC1);
    lens_map_y_.create(k.height_px, k.width_px, CV_32FC1);
    for (int v = 0; v < k.height_px; ++v) {
      for (int u = 0; u < k.width_px; ++u) {
        const Eigen::Vector2f n = rays.At(u, v);
        const bool ok = n.allFinite();
        lens_map_x_.at<float>(v, u) = ok ? static_cast<float>(k.fx_px * n.x() + k.cx_px) : -1e6f;
        lens_map_y_.at<float>(v, u) = ok ? static_cast<float>(k.fy_px * n.y() + k.cy_px) : -1e6f;
      }
    }
  }
}

const cv::Mat& SimCamera::Texture(int id) {
  auto it = textures_.find(id);
  if (it == textures_.end()) it = textures_.emplace(id, MakeAprilTagTexture(id, 10)).first;
  return it->second;
}

void SimCamera::DrawTag(const TagPlacement& tag) {
  const double half = 0.5 * tag.size * kTagPrintedCells / kTagBorderCells;
  const Eigen::Vector3d corners_T[4] = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
  std::array<Eigen::Vector3d, 4> p_CQ;
  for (int i = 0; i < 4; ++i) p_CQ[i] = tag.X_CT * corners_T[i];
  // Lambert shading of the tag plane; its outward normal is -z_T.
  const Eigen::Vector3d n_C = -tag.X_CT.linear().col(2);
  const double shade = options_.ambient + (1.0 - options_.ambient) * std::max(0.0, n_C.dot(light_to_C_));
  raster_.DrawTexturedQuad(p_CQ, Texture(tag.id), shade, 0.003);
}

RgbdImage SimCamera::Render(const SceneTruth& scene, int64_t seq, int64_t utime,
                            const std::vector<TagPlacement>& extra_tags) {
  const CameraIntrinsics& k = raster_.intrinsics();  // the pinhole; the lens comes last
  raster_.Clear();
  raster_.DrawMesh(scene.mesh);
  for (const MarkerTruth& m : scene.markers) DrawTag(PlaceMarkerOnSurface(m, scene.marker_size, options_.marker_offset));
  for (const TagPlacement& t : extra_tags) DrawTag(t);

  RgbdImage image;
  image.seq = seq;
  image.utime = utime;
  image.intrinsics = options_.intrinsics;
  image.depth_scale = options_.depth_scale;
  image.color.create(k.height_px, k.width_px, CV_8UC3);

  double gain = 1.0;
  if (options_.exposure_gain_jitter > 0.0) {
    gain = std::max(0.1, 1.0 + std::normal_distribution<double>(0.0, options_.exposure_gain_jitter)(rng_));
  }
  const Eigen::Vector3f object = (gain * options_.object_rgb).cast<float>();
  const Eigen::Vector3f background = (gain * options_.background_rgb).cast<float>();
  const float ambient = static_cast<float>(options_.ambient);
  const Eigen::Vector3f light = light_to_C_.cast<float>();
  size_t n = rng_() % kColorNoiseTable;
  const size_t stride = (rng_() % 512) * 2 + 1;
  const cv::Mat& depth = raster_.depth();
  for (int y = 0; y < k.height_px; ++y) {
    const int32_t* tri = raster_.triangle().ptr<int32_t>(y);
    const uint8_t* omask = raster_.overlay_mask().ptr<uint8_t>(y);
    const uint8_t* oval = raster_.overlay().ptr<uint8_t>(y);
    float* cosr = cos_incidence_.ptr<float>(y);
    uint8_t* rgb = image.color.ptr<uint8_t>(y);
    const float ray_y = static_cast<float>((y - k.cy_px) / k.fy_px);
    for (int x = 0; x < k.width_px; ++x) {
      Eigen::Vector3f c;
      cosr[x] = 0.0f;
      if (tri[x] >= 0) {
        const Eigen::Vector3f& nrm = raster_.face_normal(tri[x]);
        const Eigen::Vector3f ray = Eigen::Vector3f(static_cast<float>((x - k.cx_px) / k.fx_px), ray_y, 1.0f).normalized();
        cosr[x] = std::abs(nrm.dot(ray));
        c = object * (ambient + (1.0f - ambient) * std::max(0.0f, nrm.dot(light)));
      } else {
        c = background;
      }
      if (omask[x]) c.setConstant(static_cast<float>(gain * oval[x]));
      for (int ch = 0; ch < 3; ++ch) {
        n = (n + stride) & (kColorNoiseTable - 1);
        rgb[3 * x + ch] = static_cast<uint8_t>(std::clamp(c[ch] + color_noise_[n], 0.0f, 255.0f));
      }
    }
  }
  if (options_.background_depth > 0.0) {
    // A wall behind everything: fill the empty depth with it before the noise.
    cv::Mat with_wall = depth.clone();
    with_wall.setTo(cv::Scalar(options_.background_depth), depth == std::numeric_limits<float>::infinity());
    cv::Mat cos_wall = cos_incidence_.clone();
    cos_wall.setTo(cv::Scalar(1.0), depth == std::numeric_limits<float>::infinity());
    noise_.Apply(with_wall, cos_wall, &image.depth);
  } else {
    noise_.Apply(depth, cos_incidence_, &image.depth);
  }
  if (!lens_map_x_.empty()) {
    // Through the lens: colour interpolated, depth not (a depth between an
    // edge's two sides is a flying pixel no camera makes).
    cv::Mat color, depth_units;
    const cv::Scalar bg(options_.background_rgb.x(), options_.background_rgb.y(), options_.background_rgb.z());
    cv::remap(image.color, color, lens_map_x_, lens_map_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, bg);
    cv::remap(image.depth, depth_units, lens_map_x_, lens_map_y_, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
    image.color = color;
    image.depth = depth_units;
  }
  return image;
}

}  // namespace femservo::perception

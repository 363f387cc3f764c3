// DepthRegistration: a depth camera beside the colour camera, with its own
// intrinsics and lens, registered onto the colour grid, against the depth the
// colour camera itself would have measured.
#include "perception/depth_registration.h"

#include <cmath>

#include <gtest/gtest.h>

#include "perception/sample_scenes.h"
#include "perception/sim_camera.h"

namespace femservo::perception {
namespace {

SceneTruth InFrame(const SceneTruth& scene_C, const Eigen::Isometry3d& X_DC) {
  SceneTruth s = scene_C;
  for (Eigen::Vector3f& v : s.mesh.vertices_C) v = (X_DC * v.cast<double>()).cast<float>();
  for (MarkerTruth& m : s.markers) {
    m.p_CM = X_DC * m.p_CM;
    m.n_C = X_DC.linear() * m.n_C;
  }
  return s;
}

SimCameraOptions Exact(const CameraIntrinsics& k) {
  SimCameraOptions o;
  o.intrinsics = k;
  o.depth_scale = 0.0001;
  o.depth_noise.sigma_at_1m = 0.0;
  o.depth_noise.dropout_probability = 0.0;
  o.depth_noise.edge_width_px = 0;
  return o;
}

struct Agreement {
  double within_2mm = 0.0;  ///< of the colour pixels the colour camera measures (off its edges)
  double mean_error = 0.0;  ///< m, over those with a registered depth
};

Agreement Compare(const cv::Mat& registered, const cv::Mat& truth, double scale) {
  int total = 0, close = 0, measured = 0;
  double sum = 0.0;
  for (int v = 2; v < truth.rows - 2; ++v) {
    for (int u = 2; u < truth.cols - 2; ++u) {
      const uint16_t t = truth.at<uint16_t>(v, u);
      if (t == 0) continue;
      bool edge = false;  // next to a depth jump the two views rightly disagree
      for (int dv = -2; dv <= 2 && !edge; ++dv) {
        for (int du = -2; du <= 2; ++du) {
          const uint16_t n = truth.at<uint16_t>(v + dv, u + du);
          if (n == 0 || std::abs(static_cast<int>(n) - static_cast<int>(t)) > 100) edge = true;
        }
      }
      if (edge) continue;
      ++total;
      const uint16_t r = registered.at<uint16_t>(v, u);
      if (r == 0) continue;
      const double e = scale * std::abs(static_cast<int>(r) - static_cast<int>(t));
      ++measured;
      sum += e;
      close += e < 0.002;
    }
  }
  return {static_cast<double>(close) / total, measured > 0 ? sum / measured : INFINITY};
}

TEST(DepthRegistration, ADepthCameraBesideTheColourOneLandsOnTheColourGrid) {
  CameraIntrinsics color;  // 615 px, pinhole
  color.distortion_model = "brown_conrady";
  color.distortion << -0.05, 0.01, 0.0, 0.0, 0.0;
  CameraIntrinsics depth;  // a D435's wider, coarser depth camera with its own lens
  depth.fx_px = depth.fy_px = 385.0;
  depth.cx_px = 318.5;
  depth.cy_px = 238.25;
  depth.distortion_model = "brown_conrady";
  depth.distortion << 0.02, -0.01, 0.0005, 0.0, 0.0;
  Eigen::Isometry3d X_CD = Eigen::Isometry3d::Identity();  // depth 15 mm left of colour, slightly turned
  X_CD.translation() << -0.015, 0.0003, 0.0002;
  X_CD.linear() = Eigen::AngleAxisd(0.01, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();

  const SceneTruth scene = MakeSphereScene({0.02, 0.01, 0.45}, 0.09, {{0, 0, -1}}, {3}, 0.03, 48, 96);
  SimCamera color_camera(Exact(color)), depth_camera(Exact(depth));
  const RgbdImage seen_by_color = color_camera.Render(scene, 0, 0);
  const RgbdImage seen_by_depth = depth_camera.Render(InFrame(scene, X_CD.inverse()), 0, 0);

  const DepthRegistration registration(depth, X_CD, color);
  cv::Mat registered;
  registration.Register(seen_by_depth.depth, 0.0001, &registered);
  const Agreement a = Compare(registered, seen_by_color.depth, 0.0001);
  const Agreement raw = Compare(seen_by_depth.depth, seen_by_color.depth, 0.0001);  // taken as aligned
  std::printf("registered: %.1f %% within 2 mm, mean %.2f mm; taken as aligned: %.1f %%, mean %.1f mm\n",
              100 * a.within_2mm, 1e3 * a.mean_error, 100 * raw.within_2mm, 1e3 * raw.mean_error);
  EXPECT_GT(a.within_2mm, 0.97);
  EXPECT_LT(a.mean_error, 0.0005);
  EXPECT_LT(raw.within_2mm, 0.5);
}

TEST(DepthRegistration, RefusesAnotherSizeAndBadInput) {
  const DepthRegistration r(CameraIntrinsics{}, Eigen::Isometry3d::Identity(), CameraIntrinsics{});
  cv::Mat out;
  EXPECT_THROW(r.Register(cv::Mat(240, 320, CV_16UC1, cv::Scalar(500)), 0.001, &out), std::invalid_argument);
  EXPECT_THROW(r.Register(cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.5)), 0.001, &out), std::invalid_argument);
  EXPECT_THROW(r.Register(cv::Mat(480, 640, CV_16UC1, cv::Scalar(500)), 0.0, &out), std::invalid_argument);
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = NAN;
  EXPECT_THROW(DepthRegistration(CameraIntrinsics{}, bad, CameraIntrinsics{}), std::invalid_argument);
  // The same camera: registration is the identity.
  const cv::Mat d(480, 640, CV_16UC1, cv::Scalar(5000));
  r.Register(d, 0.0001, &out);
  EXPECT_EQ(cv::countNonZero(out != d), 0);
}

}  // namespace
}  // namespace femservo::perception

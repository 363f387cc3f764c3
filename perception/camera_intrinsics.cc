#include "perception/camera_intrinsics.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "common/field_check.h"

namespace femservo::perception {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// (a, b) with P(a, b) = target, by the fixed point OpenCV's undistortion
/// uses (a = (a' - tangential) / radial), to 1e-12; NaN when it does not settle.
Eigen::Vector2d InvertPolynomial(const Eigen::Matrix<double, 5, 1>& c, const Eigen::Vector2d& target) {
  Eigen::Vector2d ab = target;
  for (int i = 0; i < 50; ++i) {
    const double a = ab.x(), b = ab.y(), r2 = a * a + b * b;
    const double radial = 1.0 + r2 * (c[0] + r2 * (c[1] + r2 * c[4]));
    if (!(radial > 1e-6)) return {kNaN, kNaN};
    const Eigen::Vector2d tangential(2.0 * c[2] * a * b + c[3] * (r2 + 2.0 * a * a),
                                     c[2] * (r2 + 2.0 * b * b) + 2.0 * c[3] * a * b);
    const Eigen::Vector2d next = (target - tangential) / radial;
    if ((next - ab).norm() < 1e-12) return next;
    ab = next;
  }
  return (BrownConradyPolynomial(c, ab) - target).norm() < 1e-9 ? ab : Eigen::Vector2d(kNaN, kNaN);
}

}  // namespace

Eigen::Vector2d BrownConradyPolynomial(const Eigen::Matrix<double, 5, 1>& c, const Eigen::Vector2d& ab) {
  const double a = ab.x(), b = ab.y(), r2 = a * a + b * b;
  const double f = 1.0 + r2 * (c[0] + r2 * (c[1] + r2 * c[4]));
  return {a * f + 2.0 * c[2] * a * b + c[3] * (r2 + 2.0 * a * a),
          b * f + c[2] * (r2 + 2.0 * b * b) + 2.0 * c[3] * a * b};
}

bool operator==(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  return a.width_px == b.width_px && a.height_px == b.height_px && a.fx_px == b.fx_px && a.fy_px == b.fy_px &&
         a.cx_px == b.cx_px && a.cy_px == b.cy_px && a.distortion_model == b.distortion_model &&
         a.distortion == b.distortion;
}

void CameraIntrinsics::Validate() const { CheckFields(*this); }

bool CameraIntrinsics::HasDistortion() const { return distortion_model != "none" && !distortion.isZero(0.0); }

Eigen::Vector2d CameraIntrinsics::Normalize(double u_px, double v_px) const {
  if (!HasDistortion()) return {(u_px - cx_px) / fx_px, (v_px - cy_px) / fy_px};
  return Normalize(std::vector<Eigen::Vector2d>{{u_px, v_px}})[0];
}

std::vector<Eigen::Vector2d> CameraIntrinsics::Normalize(const std::vector<Eigen::Vector2d>& pixels) const {
  std::vector<Eigen::Vector2d> out(pixels.size());
  for (size_t i = 0; i < pixels.size(); ++i) {
    out[i] = {(pixels[i].x() - cx_px) / fx_px, (pixels[i].y() - cy_px) / fy_px};
  }
  if (!HasDistortion()) return out;
  if (distortion_model == "inverse_brown_conrady") {
    for (Eigen::Vector2d& n : out) n = BrownConradyPolynomial(distortion, n);
    return out;
  }
  // OpenCV's undistortion, iterated until it settles (its default 5 steps
  // leave ~0.1 px in an image corner of a strong lens).
  const cv::Matx33d K(fx_px, 0.0, cx_px, 0.0, fy_px, cy_px, 0.0, 0.0, 1.0);
  const std::vector<double> D(distortion.data(), distortion.data() + 5);
  std::vector<cv::Point2d> src(pixels.size()), dst;
  for (size_t i = 0; i < pixels.size(); ++i) src[i] = {pixels[i].x(), pixels[i].y()};
  cv::undistortPoints(src, dst, K, D, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Eigen::Vector2d n(dst[i].x, dst[i].y);
    // Far outside the lens' range the iteration wanders: refuse what does not map back.
    out[i] = (BrownConradyPolynomial(distortion, n) - out[i]).norm() < 1e-6 ? n : Eigen::Vector2d(kNaN, kNaN);
  }
  return out;
}

Eigen::Vector2d CameraIntrinsics::Project(const Eigen::Ref<const Eigen::Vector3d>& p_CQ) const {
  Eigen::Vector2d n(p_CQ.x() / p_CQ.z(), p_CQ.y() / p_CQ.z());
  if (HasDistortion()) {
    n = distortion_model == "brown_conrady" ? BrownConradyPolynomial(distortion, n) : InvertPolynomial(distortion, n);
  }
  return {fx_px * n.x() + cx_px, fy_px * n.y() + cy_px};
}

CameraIntrinsics CameraIntrinsics::Pinhole() const {
  CameraIntrinsics k = *this;
  k.distortion_model = "none";
  k.distortion.setZero();
  return k;
}

CameraIntrinsics D435Intrinsics() { return CameraIntrinsics{}; }

}  // namespace femservo::perception

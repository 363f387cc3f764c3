#pragma once
/// @file
/// The colour camera's intrinsics: pinhole plus the lens distortion the
/// device reports (depth is registered to this camera).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/name_value.h"

namespace femservo::perception {

/// Pixel (i, j) of an image has its centre at (u, v) = (i, j) (OpenCV's and
/// librealsense's convention; loaders of the AprilTag/OpenGL one, centre at
/// i + 0.5, convert when they read).
///
/// For p_CQ = (x, y, z) in the camera frame C (x right, y down, z forward,
/// m) the normalised point is (a, b) = (x/z, y/z) and the pixel is
/// u = fx a' + cx, v = fy b' + cy where (a', b') = D(a, b) is the lens
/// distortion:
///  - "none": D is the identity (a pinhole);
///  - "brown_conrady": OpenCV's model with coefficients (k1, k2, p1, p2, k3):
///    D(a, b) = (a f + 2 p1 a b + p2 (r² + 2 a²), b f + p1 (r² + 2 b²) + 2 p2 a b),
///    f = 1 + k1 r² + k2 r⁴ + k3 r⁶, r² = a² + b²;
///  - "inverse_brown_conrady": librealsense's RS2_DISTORTION_INVERSE_BROWN_CONRADY,
///    the same polynomial mapping the other way: (a, b) = P(a', b'), so
///    undistorting a pixel is direct and projecting iterates.
/// The coefficients are in the order librealsense's rs2_intrinsics::coeffs
/// and OpenCV's distCoeffs use.
struct CameraIntrinsics {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 615.0;
  double fy_px = 615.0;
  double cx_px = 320.0;
  double cy_px = 240.0;
  std::string distortion_model = "none";
  Eigen::Matrix<double, 5, 1> distortion = Eigen::Matrix<double, 5, 1>::Zero();  ///< k1 k2 p1 p2 k3

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(width_px).Range(1, 8192));
    a->Visit(FEMSERVO_NVP(height_px).Range(1, 8192));
    a->Visit(FEMSERVO_NVP(fx_px).Doc("focal length").Range(1e-3, 1e6));
    a->Visit(FEMSERVO_NVP(fy_px).Range(1e-3, 1e6));
    a->Visit(FEMSERVO_NVP(cx_px).Doc("principal point; pixel (i, j)'s centre is at (i, j)").Range(-1e5, 1e5));
    a->Visit(FEMSERVO_NVP(cy_px).Range(-1e5, 1e5));
    a->Visit(FEMSERVO_NVP(distortion_model)
                 .Doc("the lens model: none (pinhole), brown_conrady (OpenCV's), inverse_brown_conrady "
                      "(librealsense's)")
                 .OneOf({"none", "brown_conrady", "inverse_brown_conrady"}));
    a->Visit(FEMSERVO_NVP(distortion).Doc("k1 k2 p1 p2 k3, as OpenCV's distCoeffs").Range(-100.0, 100.0));
  }
  /// Throws std::invalid_argument naming the key unless sizes are in
  /// [1, 8192], fx, fy > 0, every value is finite and the model is known.
  void Validate() const;

  /// True when the lens model is not the identity (a model other than
  /// "none" with a non-zero coefficient).
  bool HasDistortion() const;

  /// The normalised point (x/z, y/z) of every point seen at pixel (u, v):
  /// the distortion removed (OpenCV's iterative undistortion for
  /// brown_conrady). Outside the model's range (the iteration does not
  /// settle) the result is NaN.
  Eigen::Vector2d Normalize(double u_px, double v_px) const;
  /// Normalize for many pixels at once (one OpenCV call).
  std::vector<Eigen::Vector2d> Normalize(const std::vector<Eigen::Vector2d>& pixels) const;

  /// Pixel of p_CQ, distortion applied; precondition z > 0.
  Eigen::Vector2d Project(const Eigen::Ref<const Eigen::Vector3d>& p_CQ) const;

  /// Point of C at depth z (m) seen at pixel (u, v).
  Eigen::Vector3d BackProject(double u_px, double v_px, double z) const {
    const Eigen::Vector2d n = Normalize(u_px, v_px);
    return {n.x() * z, n.y() * z, z};
  }

  /// The same camera without its distortion (what the pinhole-only parts,
  /// e.g. the renderer, use).
  CameraIntrinsics Pinhole() const;
};

/// Every value equal (the same camera).
bool operator==(const CameraIntrinsics& a, const CameraIntrinsics& b);
inline bool operator!=(const CameraIntrinsics& a, const CameraIntrinsics& b) { return !(a == b); }

/// (a', b') = D(a, b), the Brown-Conrady polynomial with coefficients
/// (k1, k2, p1, p2, k3), as OpenCV's projectPoints applies it.
Eigen::Vector2d BrownConradyPolynomial(const Eigen::Matrix<double, 5, 1>& c, const Eigen::Vector2d& ab);

/// D435-like colour intrinsics at 640x480 (fx = fy = 615 px, centred, no
/// distortion).
CameraIntrinsics D435Intrinsics();

}  // namespace femservo::perception

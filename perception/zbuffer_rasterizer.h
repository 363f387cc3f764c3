#pragma once
/// @file
/// A CPU z-buffer rasterizer for the simulated RGB-D camera.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "perception/camera_intrinsics.h"
#include "perception/scene_truth.h"

namespace femservo::perception {

/// Rasterizes triangle meshes given in the camera frame C into a depth buffer
/// (z in m, perspective-correct) with the index of the visible triangle, and
/// textured quads (the AprilTags) into an overlay on top of them.
///
/// Model/workspace split: construct once per image size, then Clear() and
/// Draw*() each frame; nothing is allocated per frame after the first.
/// Pixel (i, j) is sampled at its centre (u, v) = (i, j) (CameraIntrinsics).
class ZBufferRasterizer {
 public:
  /// Throws std::invalid_argument for bad intrinsics.
  explicit ZBufferRasterizer(const CameraIntrinsics& intrinsics);

  /// Empties the buffers (depth +inf, triangle -1, no overlay).
  void Clear();

  /// Draws every triangle with all vertices at z >= near (m); triangles that
  /// cross the near plane are skipped. Precondition: mesh.Validate() passed.
  /// Face normals (unit, in C) are kept for face_normal().
  void DrawMesh(const SurfaceMesh& mesh, double near = 0.05);

  /// Draws a planar textured quad with corners p_CQ[0..3] (in C, order: texture
  /// (0,0), (1,0), (1,1), (0,1)) into the overlay where it is no further than
  /// `depth_tolerance` (m) behind the mesh (or where no mesh is). `texture` is
  /// CV_8UC1, sampled bilinearly; the overlay value is texture * shade.
  void DrawTexturedQuad(const std::array<Eigen::Vector3d, 4>& p_CQ, const cv::Mat& texture, double shade,
                        double depth_tolerance);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  /// CV_32FC1 z (m) of the nearest surface, +inf where none.
  const cv::Mat& depth() const { return depth_; }
  /// CV_32SC1 index of the visible triangle, -1 where none.
  const cv::Mat& triangle() const { return triangle_; }
  /// CV_8UC1 overlay intensity, valid where overlay_mask() is 255.
  const cv::Mat& overlay() const { return overlay_; }
  const cv::Mat& overlay_mask() const { return overlay_mask_; }
  /// Unit normal (in C) of triangle t of the last DrawMesh.
  const Eigen::Vector3f& face_normal(int t) const { return normals_C_[static_cast<size_t>(t)]; }

 private:
  CameraIntrinsics intrinsics_;
  cv::Mat depth_;
  cv::Mat triangle_;
  cv::Mat overlay_;
  cv::Mat overlay_mask_;
  cv::Mat overlay_depth_;
  std::vector<Eigen::Vector3f> normals_C_;
};

}  // namespace femservo::perception

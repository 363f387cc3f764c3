#pragma once
/// @file
/// Which part of the model's boundary surface the camera sees.

#include <Eigen/Core>
#include <vector>

#include "fem_server/mesh/tet_mesh.h"
#include "fem_server/tracking/tracking_params.h"

namespace femservo::fem {

/// Visibility of the boundary triangles and nodes of a mesh from a pinhole
/// camera at the origin of frame C looking along +z_C.
///
/// A triangle is visible if (1) all its vertices have z_C >= min_depth,
/// (2) it faces the camera: n . v < -min_facing_cos, n its outward unit
/// normal and v the unit ray from the camera to its centroid, and (3) one of
/// four sample points (its centroid and three points between the centroid
/// and its vertices) passes the z-buffer test. A node is visible if it is a
/// vertex of a visible triangle and passes the z-buffer test itself.
///
/// The z-buffer: the facing triangles, projected to (x/z, y/z), are
/// rasterised into a square of visibility_resolution_px pixels over their
/// image's bounding box, keeping the nearest depth per pixel (perspective
/// correct: 1/z interpolated); a point passes if its depth is at most
/// visibility_depth_tolerance behind the stored depth of its pixel (a pixel
/// that no triangle covers passes everything). At 96 px a 0.1 m object at
/// 0.5 m gets about 1 mm pixels.
///
/// Model/workspace: the surface and tuning are fixed at construction; all
/// buffers are allocated there, so Compute allocates nothing.
/// Frames and units: positions p_CN in C, metres.
class SurfaceVisibility {
 public:
  /// Throws std::invalid_argument if params.Validate() does, or if a
  /// triangle of `surface` refers to a node outside [0, num_nodes).
  SurfaceVisibility(int num_nodes, const SurfaceMesh& surface, const TrackingParams& params);

  /// Computes the visible triangles and nodes at node positions p_CN
  /// (3 x num_nodes, finite). Throws std::invalid_argument if p_CN has the
  /// wrong number of columns.
  void Compute(const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN);

  /// Whether point p_CQ passes the z-buffer test of the last Compute (and
  /// has z >= min_depth).
  bool PassesDepthTest(const Eigen::Vector3d& p_CQ) const;

  /// Indices (columns of surface.triangles) of the visible triangles, ascending.
  const std::vector<int>& visible_triangles() const { return visible_triangles_; }
  /// Node indices of the visible nodes, ascending.
  const std::vector<int>& visible_nodes() const { return visible_nodes_; }
  /// Per triangle: 1 if visible, else 0.
  const std::vector<char>& triangle_visible() const { return triangle_visible_; }
  /// Per node: 1 if visible, else 0.
  const std::vector<char>& node_visible() const { return node_visible_; }
  /// Nodes of the visible triangles, whether they pass the depth test or
  /// not (a silhouette vertex may be hidden yet bound a visible triangle).
  const std::vector<int>& visible_triangle_nodes() const { return visible_triangle_nodes_; }
  const SurfaceMesh& surface() const { return surface_; }

 private:
  void Rasterise(int t, const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN);
  float StoredDepth(double u, double v) const;

  int num_nodes_;
  SurfaceMesh surface_;
  TrackingParams params_;
  // Image of the z-buffer: pixel (i, j) covers
  // u in [u0_ + i px_, u0_ + (i + 1) px_), v likewise, u = x/z, v = y/z.
  int width_ = 0;
  int height_ = 0;
  double u0_ = 0;
  double v0_ = 0;
  double px_ = 1;
  std::vector<float> depth_;
  std::vector<char> facing_;
  std::vector<char> triangle_visible_;
  std::vector<char> node_visible_;
  std::vector<char> node_mark_;
  std::vector<int> visible_triangles_;
  std::vector<int> visible_nodes_;
  std::vector<int> visible_triangle_nodes_;
};

}  // namespace femservo::fem

#pragma once
/// @file
/// What the simulated camera sees: a triangle surface mesh in the camera
/// frame C and the AprilTag markers on it (the content of SIM_OBJECT_TRUTH).

#include <vector>

#include <Eigen/Core>

namespace femservo::perception {

/// A triangle mesh; vertices in C (m), triangles counter-clockwise seen from
/// outside (so the face normal (b - a) x (c - a) points outwards).
struct SurfaceMesh {
  std::vector<Eigen::Vector3f> vertices_C;
  std::vector<Eigen::Vector3i> triangles;

  /// Throws std::invalid_argument unless every index is in range and every
  /// vertex is finite.
  void Validate() const;
};

/// One AprilTag 36h11 marker on the surface.
struct MarkerTruth {
  int id = 0;
  Eigen::Vector3d p_CM = Eigen::Vector3d::Zero();  ///< tag centre in C, m
  Eigen::Vector3d n_C = Eigen::Vector3d::UnitZ();  ///< unit outward surface normal at the tag, in C
};

struct SceneTruth {
  SurfaceMesh mesh;
  std::vector<MarkerTruth> markers;
  double marker_size = 0.03;  ///< m, tag side, black border to black border

  /// Mesh checks, plus unit normals, finite positions, marker_size > 0 when
  /// there are markers. Throws std::invalid_argument.
  void Validate() const;
};

}  // namespace femservo::perception

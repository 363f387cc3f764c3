#pragma once
/// @file
/// Simple closed meshes with markers, for tests, benchmarks and demos.

#include <vector>

#include <Eigen/Core>

#include "perception/scene_truth.h"

namespace femservo::perception {

/// A UV sphere of `radius` (m) centred at p_CO (in C), with `n_lat` rings and
/// `n_lon` segments: 2 n_lon (n_lat - 1) triangles. Throws for n_lat < 2, n_lon < 3.
SurfaceMesh MakeUvSphere(const Eigen::Vector3d& p_CO, double radius, int n_lat, int n_lon);

/// An axis-aligned box of half sizes `half_size` (m) centred at p_CO, each face
/// split into n x n squares (12 n^2 triangles).
SurfaceMesh MakeBox(const Eigen::Vector3d& p_CO, const Eigen::Vector3d& half_size, int n);

/// A sphere scene: the sphere and one marker per direction in `directions_C`
/// (normalised here), the tag centre on the sphere surface.
SceneTruth MakeSphereScene(const Eigen::Vector3d& p_CO, double radius, const std::vector<Eigen::Vector3d>& directions_C,
                           const std::vector<int>& ids, double marker_size, int n_lat = 24, int n_lon = 48);

}  // namespace femservo::perception

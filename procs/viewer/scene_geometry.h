#pragma once
/// @file
/// The geometry the viewer derives from the messages (pure, no LCM): the
/// surface of a tetrahedral mesh, the decimation of a cloud, poses.

#include <array>
#include <cstdint>
#include <vector>

namespace femservo::viewer {

/// The boundary triangles of a tetrahedral mesh: the faces that belong to one
/// tetrahedron only, each oriented with its normal pointing out of its
/// tetrahedron at positions `xyz` (3 per node). `tets` holds 4 node indices
/// per tetrahedron. Throws std::invalid_argument naming the bad index when
/// one is outside [0, n_nodes) or `tets` is not a multiple of 4.
std::vector<int32_t> SurfaceTriangles(const std::vector<int32_t>& tets, const std::vector<float>& xyz);

/// Every k-th point is kept, k = ceil(n / max_points) (1 when n <= max_points).
int DecimationStride(int n, int max_points);
/// How many points a cloud of n keeps: ceil(n / DecimationStride(n, max_points)).
int DecimatedCount(int n, int max_points);

/// A rigid pose: translation (m) and unit quaternion (x, y, z, w).
struct Pose {
  std::array<double, 3> p{0, 0, 0};
  std::array<double, 4> q{0, 0, 0, 1};
};
/// From a 4x4 row-major homogeneous matrix (the messages' X_AB layout).
Pose PoseFromRowMajor(const double* X);
/// X_AB X_CB^-1 = X_AC, both 4x4 row-major: e.g. X_BC from X_BG and X_CG.
std::array<double, 16> ComposeWithInverse(const double* X_AB, const double* X_CB);
/// The quaternion turning +x onto the direction d (any length > 0).
std::array<double, 4> QuaternionFromXTo(const std::array<double, 3>& d);

}  // namespace femservo::viewer

#pragma once
/// @file
/// Closest point on a triangle, with its barycentric coordinates.
///
/// Frames and units: all points in one frame, metres.

#include <Eigen/Core>

namespace femservo::fem {

/// A point on a triangle (a, b, c): p = bary(0) a + bary(1) b + bary(2) c,
/// bary >= 0 summing to 1.
struct TrianglePoint {
  Eigen::Vector3d p;
  Eigen::Vector3d bary;
};

/// The point of triangle (a, b, c) closest to q (Voronoi regions of the
/// vertices, edges and face). A degenerate triangle (collinear or repeated
/// vertices) gives a point on it too.
TrianglePoint ClosestPointOnTriangle(const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                                     const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace femservo::fem

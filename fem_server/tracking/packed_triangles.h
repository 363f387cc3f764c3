#pragma once
/// @file
/// The visible triangles of one step, packed for many closest-point queries.

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "fem_server/tracking/triangle_geometry.h"

namespace femservo::fem {

/// One packed triangle (a, b, c): what a closest-point query needs, computed
/// once per step. For a query q, with d = q - a:
///  - s = n . d is its signed distance to the plane (n the unit normal);
///  - o_j = e_j . d + f_j, for j = a, b, c, is the signed distance of its
///    projection beyond the edge opposite corner j, in the plane (> 0 on
///    the far side of that edge from the triangle);
///  - beta_b = g_b . d, beta_c = g_c . d and 1 - beta_b - beta_c are the
///    barycentrics of the projection.
/// If max_j o_j <= 0 the projection is inside and the closest point, at
/// squared distance s^2. Else the projection is at least max_j o_j from the
/// triangle in its plane, so s^2 + (max_j o_j)^2 is a lower bound of the
/// squared distance, which rejects most triangles before the exact Voronoi
/// walk of ClosestPointOnTriangle. A degenerate triangle (collinear or
/// repeated corners) has no such plane: it always takes the walk.
struct PackedTriangle {
  int triangle;  // column of the triangles matrix
  bool degenerate;
  Eigen::Vector3d a, n;
  Eigen::Vector3d e_a, e_b, e_c;
  double f_a;  // f_b = f_c = 0: corner a is on both of those edges
  Eigen::Vector3d g_b, g_c;
  Eigen::Vector3d b, c;
};

/// The triangles of one step, packed (PackedTriangle) in the order they were
/// given, for the tracker's cloud->mesh search.
///
/// Frames and units: any one frame, metres. Pack allocates nothing.
class PackedTriangles {
 public:
  /// Rejections tolerate this much round-off between a bound and the exact
  /// distance: bound_sq > best_sq (1 + kRelativeSlack) + kAbsoluteSlackSq
  /// (that is, (1e-9 m)^2), far below any gap that matters.
  static constexpr double kRelativeSlack = 1e-9;
  static constexpr double kAbsoluteSlackSq = 1e-18;  // m^2

  /// For triangles that are columns of a matrix with `num_triangles` columns.
  explicit PackedTriangles(int num_triangles = 0);

  /// Packs triangles.col(t) for t in `which` (slot k holds which[k]), corners
  /// in the columns of p_CN. Preconditions (not checked: called per step):
  /// finite positions, valid indices, which.size() <= num_triangles.
  void Pack(const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN, const Eigen::Matrix3Xi& triangles,
            const std::vector<int>& which);

  /// Offers slot k to a query at q whose best squared distance so far is
  /// *best_sq (m^2). If the triangle's closest point to q is at squared
  /// distance <= *best_sq, sets *best_sq, sets *inside to whether that point
  /// is the projection (for Resolve) and returns true; else returns false
  /// and leaves both. ClosestPointOnTriangle's distance to round-off.
  bool Offer(int k, const Eigen::Vector3d& q, double* best_sq, bool* inside) const;

  /// The closest point of slot k to q: the projection if `inside` (the
  /// caller found max_j o_j <= 0), else ClosestPointOnTriangle's. Inline:
  /// called once per cloud point.
  TrianglePoint Resolve(int k, const Eigen::Vector3d& q, bool inside) const {
    const PackedTriangle& t = slots_[k];
    if (!inside) return ClosestPointOnTriangle(q, t.a, t.b, t.c);
    const Eigen::Vector3d d = q - t.a;
    const double beta_b = t.g_b.dot(d);
    const double beta_c = t.g_c.dot(d);
    return {q - t.n.dot(d) * t.n, Eigen::Vector3d(1.0 - beta_b - beta_c, beta_b, beta_c)};
  }

  /// Number of packed triangles.
  int size() const { return size_; }
  const PackedTriangle& slot(int k) const { return slots_[k]; }
  /// The column of `triangles` in slot k.
  int triangle(int k) const { return slots_[k].triangle; }
  /// The slot of column t of `triangles`, or -1 if it was not packed.
  int slot_of(int t) const { return slot_of_[t]; }

  /// True if bound_sq rules out beating best_sq (see kRelativeSlack).
  static bool RulesOut(double bound_sq, double best_sq) {
    return bound_sq > best_sq * (1 + kRelativeSlack) + kAbsoluteSlackSq;
  }

 private:
  std::vector<PackedTriangle> slots_;
  std::vector<int> slot_of_;
  int size_ = 0;
};

}  // namespace femservo::fem

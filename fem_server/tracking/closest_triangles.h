#pragma once
/// @file
/// Closest triangles of many points at once, triangle by triangle.

#include <vector>

#include "fem_server/tracking/packed_triangles.h"
#include "fem_server/tracking/triangle_grid.h"

namespace femservo::fem {

/// For every point held in the cells of a TriangleGrid, the nearest of its
/// candidate triangles: those whose cell range holds the point's cell.
///
/// The search runs triangle by triangle over the contiguous runs of points
/// in its range (UniformGrid::RowPoints), so a triangle's data stay in
/// registers and the inner loop over points, two at a time in vector
/// lanes, has no data-dependent branch.
/// That loop keeps, per point, the nearest triangle whose projection is
/// inside (exact: the plane distance) and defers an outside triangle, whose
/// exact distance needs ClosestPointOnTriangle, unless its lower bound
/// (PackedTriangle) already loses; the deferred ones are settled at the end,
/// where most lose to the final best without the exact walk.
///
/// The answer is the nearest candidate within the bound; between candidates
/// at the same distance (round-off apart; a closest point on a shared edge
/// or corner) the choice is arbitrary but deterministic, and the point
/// found is the same.
///
/// Frames and units: those of the grid, metres. Workspace: buffers grow to
/// the largest sizes met, after which Run allocates nothing.
class ClosestTriangles {
 public:
  /// Searches the points held by `points`, for candidates within squared
  /// distance bound_sq (m^2) among the triangles packed in `triangles`,
  /// whose ranges `grid` holds (same order). Precondition: `points` has the
  /// cells of `grid` (grid.points(), or a UniformGrid built with grid.box()
  /// and grid.cell_size()).
  void Run(const PackedTriangles& triangles, const TriangleGrid& grid, const UniformGrid& points,
           double bound_sq);

  /// For held point h of the last Run's points:
  /// the slot of the nearest candidate, or -1 if none is within the bound.
  int slot(int h) const { return static_cast<int>(slot_[h]); }
  /// Its squared distance (m^2), or bound_sq if none.
  double distance_sq(int h) const { return best_sq_[h]; }
  /// Whether its projection is inside (the argument of PackedTriangles::Resolve).
  bool inside(int h) const { return walked_[h] == 0; }

 private:
  struct Deferred {
    int point;  // binned position
    int slot;
    double bound_sq;
  };
  void SearchTriangle(const PackedTriangle& t, int slot, const TriangleGrid::CellRange& range,
                      const UniformGrid& points);

  // Per binned point. The slot is a double (exact for these integers) so
  // that the vectorised loop updates it with the same blend as best_sq_.
  std::vector<double> best_sq_;
  std::vector<double> slot_;
  std::vector<char> walked_;  // 1 if the answer came from the exact walk
  std::vector<Deferred> deferred_;
  int num_deferred_ = 0;
};

}  // namespace femservo::fem

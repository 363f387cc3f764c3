#pragma once
/// @file
/// A uniform grid that bins triangles and query points into the same cells,
/// for closest-point queries near a surface.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "fem_server/tracking/uniform_grid.h"

namespace femservo::fem {

/// The cubic cells of an axis-aligned box. Each triangle gets the range of
/// cells that its bounding box, grown by `margin`, overlaps; query points
/// are binned into the same cells (a UniformGrid). So for a point q whose
/// closest point on the triangles is within `margin`, the triangle holding
/// that closest point has q's cell in its range: searching, per triangle,
/// the points binned in its range (ClosestTriangles) is exact for them.
/// Farther points need another search (the caller's).
///
/// The points of the cells (i0..i1, j, k) of one row are contiguous in the
/// binned order (UniformGrid::RowPoints), so a triangle's range is a few
/// contiguous runs of points.
///
/// Frames and units: any one frame, metres. Build and Bin reuse their
/// buffers: after the first calls of the largest sizes they allocate nothing.
class TriangleGrid {
 public:
  /// Inclusive cell ranges along x, y, z.
  struct CellRange {
    int lo[3];
    int hi[3];
  };

  /// At most `max_cells` cells (>= 1). Throws std::invalid_argument if not.
  explicit TriangleGrid(int max_cells = 32768);

  /// Rebuilds over `box` with cells of side about `cell_size` (m, enlarged
  /// to respect max_cells), with the ranges of the triangles
  /// triangles.col(t) for t in `which`, vertices in the columns of p_CN,
  /// grown by `margin` (m, >= 0). Drops the binned points.
  /// Preconditions (not checked: called per step): box not empty, finite
  /// positions, valid indices.
  void Build(const Eigen::AlignedBox3d& box, double cell_size, double margin,
             const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN, const Eigen::Matrix3Xi& triangles,
             const std::vector<int>& which);

  /// Bins the first `count` columns of `points` (finite); points outside
  /// the box are left out (they have no candidate triangle). Replaces the
  /// points binned before.
  void Bin(const Eigen::Ref<const Eigen::Matrix3Xd>& points, int count);

  /// The cell range of the triangle at position w of the last Build's `which`.
  const CellRange& range(int w) const { return ranges_[w]; }
  /// The binned points, in the cells of the triangles.
  const UniformGrid& points() const { return points_; }
  /// The box and the cell size asked at Build: a UniformGrid built with
  /// them has the same cells (for ClosestTriangles with other points).
  const Eigen::AlignedBox3d& box() const { return box_; }
  double cell_size() const { return cell_size_; }
  double margin() const { return margin_; }

 private:
  UniformGrid points_;
  Eigen::AlignedBox3d box_;
  double cell_size_ = 1.0;  // as asked: points_ derives the same cells from it
  double margin_ = 0.0;
  std::vector<CellRange> ranges_;
};

}  // namespace femservo::fem

#pragma once
/// @file
/// A uniform grid that bins triangles and query points into the same cells,
/// for closest-point queries near a surface.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace femservo::fem {

/// The cubic cells of an axis-aligned box. Each triangle gets the range of
/// cells that its bounding box, grown by `margin`, overlaps; query points
/// are binned into the cells (counting sort). So for a point q whose
/// closest point on the triangles is within `margin`, the triangle holding
/// that closest point has q's cell in its range: searching, per triangle,
/// the points binned in its range (ClosestTriangles) is exact for them.
/// Farther points need another search (the caller's).
///
/// The points of the cells (i0..i1, j, k) of one row are contiguous in the
/// binned order, so a triangle's range is a few contiguous runs of points.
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
  /// Binned points of cells (i0..i1, j, k): positions [*begin, *end) in the
  /// binned order. Preconditions: 0 <= i0 <= i1 < dims, likewise j, k.
  void RowPoints(int i0, int i1, int j, int k, int* begin, int* end) const {
    const int row = dims_[0] * (j + dims_[1] * k);
    *begin = cell_start_[row + i0];
    *end = cell_start_[row + i1 + 1];
  }
  /// Number of binned points (inside the box).
  int num_binned() const { return static_cast<int>(column_.size()); }
  /// Binned point h: its coordinates and its column in the points given to Bin.
  const double* x() const { return x_.data(); }
  const double* y() const { return y_.data(); }
  const double* z() const { return z_.data(); }
  int column(int h) const { return column_[h]; }

  double margin() const { return margin_; }
  double cell_size() const { return cell_size_; }

 private:
  int CellOf(int axis, double x) const;

  int max_cells_;
  Eigen::AlignedBox3d box_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_size_ = 1.0;
  double inv_cell_size_ = 1.0;
  double margin_ = 0.0;
  int dims_[3] = {1, 1, 1};
  std::vector<CellRange> ranges_;
  // CSR: binned points of cell k at [cell_start_[k], cell_start_[k + 1]).
  std::vector<int> cell_start_;
  std::vector<double> x_, y_, z_;  // SoA, for the search's vectorised loop
  std::vector<int> column_;
  std::vector<int> point_cell_;  // scratch: cell of each point given to Bin, or -1
};

}  // namespace femservo::fem

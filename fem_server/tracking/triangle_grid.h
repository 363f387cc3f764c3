#pragma once
/// @file
/// A uniform grid of triangles, for closest-point queries near a surface.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace femservo::fem {

/// Triangles binned into the cubic cells of an axis-aligned box: each cell
/// lists the triangles whose bounding box, grown by `margin`, overlaps it.
/// So for a query point q whose closest point on the triangles is within
/// `margin`, the triangle holding that closest point is in the list of q's
/// cell: one cell is searched instead of a ring of cells, and the answer is
/// exact. Farther points need another search (the caller's).
///
/// Frames and units: any one frame, metres. Build reuses its buffers: after
/// the first builds of the largest size it allocates nothing.
class TriangleGrid {
 public:
  /// At most `max_cells` cells (>= 1). Throws std::invalid_argument if not.
  explicit TriangleGrid(int max_cells = 32768);

  /// Rebuilds over `box` with cells of side about `cell_size` (m, enlarged
  /// to respect max_cells), from the triangles triangles.col(t) for t in
  /// `which`, vertices in the columns of p_CN, grown by `margin` (m, >= 0).
  /// Preconditions (not checked: called per step): box not empty, finite
  /// positions, valid indices.
  void Build(const Eigen::AlignedBox3d& box, double cell_size, double margin,
             const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN, const Eigen::Matrix3Xi& triangles,
             const std::vector<int>& which);

  /// The triangles (columns of `triangles`) listed in the cell of q, as a
  /// range [*begin, *end); empty if q is outside the box.
  void Candidates(const Eigen::Vector3d& q, const int** begin, const int** end) const;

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
  std::vector<int> cell_start_;  // CSR: triangles of cell k at [cell_start_[k], cell_start_[k + 1])
  std::vector<int> entries_;
  std::vector<int> ranges_;  // scratch: per listed triangle, its cell range (6 ints)
};

}  // namespace femservo::fem

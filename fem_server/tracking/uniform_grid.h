#pragma once
/// @file
/// A uniform grid of points for nearest-neighbour queries within a radius.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace femservo::fem {

/// Points binned into the cubic cells of an axis-aligned box (counting sort,
/// O(points + cells) to build), for nearest-point queries within a maximum
/// distance by growing rings of cells. For the tracker's clouds (10^4 points
/// near a 0.1 m surface) it builds in a fraction of a kd-tree's time and
/// answers a query in a few microseconds.
///
/// Frames and units: any one frame, metres. The grid keeps a copy of the
/// points it holds; Build reuses its buffers, so after the first builds of
/// the largest size it allocates nothing.
class UniformGrid {
 public:
  /// A grid with at most `max_cells` cells (>= 1; Build enlarges the cells
  /// to respect it). Throws std::invalid_argument if max_cells < 1.
  explicit UniformGrid(int max_cells = 32768);

  /// Rebuilds the grid over `box` with cubic cells of side about
  /// `cell_size` (> 0, m; enlarged if the box would need more than
  /// max_cells), from the first `count` columns of `points`. Points outside
  /// the box are left out. Preconditions (not checked: called per step):
  /// box not empty, finite; 0 <= count <= points.cols(); points finite.
  void Build(const Eigen::AlignedBox3d& box, double cell_size,
             const Eigen::Ref<const Eigen::Matrix3Xd>& points, int count);

  /// Index (a column of the points given to Build) of the point nearest to
  /// q among those within `max_distance` (m) of it, or -1 if there is none;
  /// sets *distance_sq to its squared distance (m^2). Ties go to the point
  /// met first (deterministic).
  int Nearest(const Eigen::Vector3d& q, double max_distance, double* distance_sq) const;

  /// Number of points held (inside the box).
  int num_points() const { return static_cast<int>(index_.size()); }
  /// Side of a cell after Build, m.
  double cell_size() const { return cell_size_; }

  /// Cells along `axis` after Build.
  int dims(int axis) const { return dims_[axis]; }
  /// The cell index along `axis` of coordinate x, clamped into the grid.
  int CellOf(int axis, double x) const;
  /// The held points of cells (i0..i1, j, k), contiguous in the held order:
  /// positions [*begin, *end). Preconditions: 0 <= i0 <= i1 < dims(0),
  /// 0 <= j < dims(1), 0 <= k < dims(2).
  void RowPoints(int i0, int i1, int j, int k, int* begin, int* end) const {
    const int row = dims_[0] * (j + dims_[1] * k);
    *begin = cell_start_[row + i0];
    *end = cell_start_[row + i1 + 1];
  }
  /// Coordinates of the held points in the held order (SoA, for vectorised
  /// loops), and the column of held point h in the points given to Build.
  const double* x() const { return x_.data(); }
  const double* y() const { return y_.data(); }
  const double* z() const { return z_.data(); }
  int index(int h) const { return index_[h]; }
  /// The held position of column p of the points given to Build (the
  /// inverse of index), or -1 if it is outside the box. 0 <= p < count.
  int held(int p) const { return held_[p]; }

 private:
  // Visits the cells at Chebyshev distance exactly r from cell c, updating
  // best / best_sq.
  void SearchRing(const int c[3], int r, const Eigen::Vector3d& q, int* best,
                  double* best_sq) const;
  void SearchCell(int i, int j, int k, const Eigen::Vector3d& q, int* best, double* best_sq) const;

  int max_cells_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_size_ = 1.0;
  double inv_cell_size_ = 1.0;
  int dims_[3] = {1, 1, 1};
  std::vector<int> cell_start_;    // CSR: points of cell k at [cell_start_[k], cell_start_[k + 1])
  std::vector<int> index_;         // original column of each held point, in cell order
  std::vector<double> x_, y_, z_;  // their coordinates, in cell order
  std::vector<int> held_;  // per input point: its cell while binning, then its held position
};

}  // namespace femservo::fem

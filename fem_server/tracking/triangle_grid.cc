#include "fem_server/tracking/triangle_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace femservo::fem {

TriangleGrid::TriangleGrid(int max_cells) : max_cells_(max_cells) {
  if (max_cells < 1) {
    throw std::invalid_argument("TriangleGrid: max_cells = " + std::to_string(max_cells) +
                                ": must be >= 1");
  }
  cell_start_.reserve(static_cast<size_t>(max_cells) + 1);
  box_.setEmpty();
}

int TriangleGrid::CellOf(int axis, double x) const {
  const double s = (x - origin_(axis)) * inv_cell_size_;
  if (!(s > 0)) return 0;
  return std::min(static_cast<int>(s), dims_[axis] - 1);
}

void TriangleGrid::Build(const Eigen::AlignedBox3d& box, double cell_size, double margin,
                         const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN,
                         const Eigen::Matrix3Xi& triangles, const std::vector<int>& which) {
  box_ = box;
  origin_ = box.min();
  margin_ = margin;
  const Eigen::Vector3d extent = box.sizes().cwiseMax(1e-9);
  // A bad size must not hang the loop below: fall back to 1 mm.
  double h = std::isfinite(cell_size) && cell_size > 1e-9 ? cell_size : 1e-3;
  for (int round = 0; round < 64; ++round) {
    double cells = 1;
    for (int a = 0; a < 3; ++a) cells *= std::ceil(extent(a) / h);
    if (cells <= max_cells_) break;
    h *= std::max(1.1, std::cbrt(cells / max_cells_));
  }
  cell_size_ = h;
  inv_cell_size_ = 1.0 / h;
  for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, static_cast<int>(std::ceil(extent(a) / h)));

  ranges_.resize(which.size());
  for (size_t w = 0; w < which.size(); ++w) {
    const int t = which[w];
    Eigen::AlignedBox3d b(p_CN.col(triangles(0, t)));
    b.extend(p_CN.col(triangles(1, t)));
    b.extend(p_CN.col(triangles(2, t)));
    CellRange& r = ranges_[w];
    for (int a = 0; a < 3; ++a) {
      r.lo[a] = CellOf(a, b.min()(a) - margin);
      r.hi[a] = CellOf(a, b.max()(a) + margin);
    }
  }
  const int num_cells = dims_[0] * dims_[1] * dims_[2];
  cell_start_.assign(static_cast<size_t>(num_cells) + 1, 0);
  column_.clear();
}

void TriangleGrid::Bin(const Eigen::Ref<const Eigen::Matrix3Xd>& points, int count) {
  const int num_cells = dims_[0] * dims_[1] * dims_[2];
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  point_cell_.resize(static_cast<size_t>(count));
  int held = 0;
  for (int p = 0; p < count; ++p) {
    const Eigen::Vector3d q = points.col(p);
    if (!box_.contains(q)) {
      point_cell_[p] = -1;
      continue;
    }
    const int k = CellOf(0, q(0)) + dims_[0] * (CellOf(1, q(1)) + dims_[1] * CellOf(2, q(2)));
    point_cell_[p] = k;
    ++cell_start_[k + 1];
    ++held;
  }
  for (int k = 0; k < num_cells; ++k) cell_start_[k + 1] += cell_start_[k];
  x_.resize(static_cast<size_t>(held));
  y_.resize(static_cast<size_t>(held));
  z_.resize(static_cast<size_t>(held));
  column_.resize(static_cast<size_t>(held));
  // Fill in input order: cell_start_[k] walks through cell k, then is
  // restored by the shift below.
  for (int p = 0; p < count; ++p) {
    const int k = point_cell_[p];
    if (k < 0) continue;
    const int slot = cell_start_[k]++;
    x_[slot] = points(0, p);
    y_[slot] = points(1, p);
    z_[slot] = points(2, p);
    column_[slot] = p;
  }
  for (int k = num_cells; k > 0; --k) cell_start_[k] = cell_start_[k - 1];
  cell_start_[0] = 0;
}

}  // namespace femservo::fem

#include "fem_server/tracking/uniform_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace femservo::fem {

UniformGrid::UniformGrid(int max_cells) : max_cells_(max_cells) {
  if (max_cells < 1) {
    throw std::invalid_argument("UniformGrid: max_cells = " + std::to_string(max_cells) +
                                ": must be >= 1");
  }
  cell_start_.reserve(static_cast<size_t>(max_cells) + 1);
}

int UniformGrid::CellOf(int axis, double x) const {
  const double s = (x - origin_(axis)) * inv_cell_size_;
  if (!(s > 0)) return 0;
  const int i = static_cast<int>(s);
  return std::min(i, dims_[axis] - 1);
}

void UniformGrid::Build(const Eigen::AlignedBox3d& box, double cell_size,
                        const Eigen::Ref<const Eigen::Matrix3Xd>& points, int count) {
  origin_ = box.min();
  const Eigen::Vector3d extent = box.sizes().cwiseMax(1e-9);
  // A bad size must not hang the loop below: fall back to 1 mm.
  double h = std::isfinite(cell_size) && cell_size > 1e-9 ? cell_size : 1e-3;
  // Enlarge the cells until the grid fits in max_cells_ (at most a few
  // rounds: each multiplies the cell count by about 1/1.33^3).
  for (int round = 0; round < 64; ++round) {
    double cells = 1;
    for (int a = 0; a < 3; ++a) cells *= std::ceil(extent(a) / h);
    if (cells <= max_cells_) break;
    h *= std::max(1.1, std::cbrt(cells / max_cells_));
  }
  cell_size_ = h;
  inv_cell_size_ = 1.0 / h;
  for (int a = 0; a < 3; ++a) {
    dims_[a] = std::max(1, static_cast<int>(std::ceil(extent(a) / h)));
  }
  const int num_cells = dims_[0] * dims_[1] * dims_[2];

  cell_start_.assign(static_cast<size_t>(num_cells) + 1, 0);
  held_.resize(static_cast<size_t>(count));
  if (count == 0) {
    index_.clear();
    x_.clear();
    y_.clear();
    z_.clear();
    return;
  }
  // CellOf with the geometry in locals: the compiler cannot keep members in
  // registers across the int stores below.
  const Eigen::Vector3d origin = origin_;
  const double inv = inv_cell_size_;
  const int nx = dims_[0], ny = dims_[1], nz = dims_[2];
  auto cell_of = [inv](double x, double o, int n) {
    const double s = (x - o) * inv;
    return s > 0 ? std::min(static_cast<int>(s), n - 1) : 0;
  };
  int held = 0;
  for (int p = 0; p < count; ++p) {
    const Eigen::Vector3d x = points.col(p);
    if (!box.contains(x)) {
      held_[p] = -1;
      continue;
    }
    const int k = cell_of(x(0), origin(0), nx) +
                  nx * (cell_of(x(1), origin(1), ny) + ny * cell_of(x(2), origin(2), nz));
    held_[p] = k;
    ++cell_start_[k + 1];
    ++held;
  }
  for (int k = 0; k < num_cells; ++k) cell_start_[k + 1] += cell_start_[k];
  index_.resize(static_cast<size_t>(held));
  x_.resize(static_cast<size_t>(held));
  y_.resize(static_cast<size_t>(held));
  z_.resize(static_cast<size_t>(held));
  // Fill in input order: cell_start_[k] walks through cell k, then is
  // restored by the shift below.
  int* start = cell_start_.data();
  for (int p = 0; p < count; ++p) {
    const int k = held_[p];
    if (k < 0) continue;
    const int slot = start[k]++;
    held_[p] = slot;
    index_[slot] = p;
    x_[slot] = points(0, p);
    y_[slot] = points(1, p);
    z_[slot] = points(2, p);
  }
  for (int k = num_cells; k > 0; --k) start[k] = start[k - 1];
  start[0] = 0;
}

void UniformGrid::SearchCell(int i, int j, int k, const Eigen::Vector3d& q, int* best,
                             double* best_sq) const {
  const int cell = i + dims_[0] * (j + dims_[1] * k);
  const int end = cell_start_[cell + 1];
  for (int s = cell_start_[cell]; s < end; ++s) {
    const double dx = x_[s] - q(0);
    const double dy = y_[s] - q(1);
    const double dz = z_[s] - q(2);
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < *best_sq) {
      *best_sq = d2;
      *best = s;
    }
  }
}

void UniformGrid::SearchRing(const int c[3], int r, const Eigen::Vector3d& q, int* best,
                             double* best_sq) const {
  const int k0 = std::max(0, c[2] - r);
  const int k1 = std::min(dims_[2] - 1, c[2] + r);
  const int j0 = std::max(0, c[1] - r);
  const int j1 = std::min(dims_[1] - 1, c[1] + r);
  for (int k = k0; k <= k1; ++k) {
    for (int j = j0; j <= j1; ++j) {
      const bool shell = std::abs(k - c[2]) == r || std::abs(j - c[1]) == r;
      if (shell) {
        const int i0 = std::max(0, c[0] - r);
        const int i1 = std::min(dims_[0] - 1, c[0] + r);
        for (int i = i0; i <= i1; ++i) SearchCell(i, j, k, q, best, best_sq);
      } else {
        // Inside the cube in j and k: only the two end cells in i are on the ring.
        if (c[0] - r >= 0) SearchCell(c[0] - r, j, k, q, best, best_sq);
        if (r > 0 && c[0] + r < dims_[0]) SearchCell(c[0] + r, j, k, q, best, best_sq);
      }
    }
  }
}

int UniformGrid::Nearest(const Eigen::Vector3d& q, double max_distance, double* distance_sq) const {
  *distance_sq = std::numeric_limits<double>::infinity();
  if (index_.empty() || !(max_distance > 0)) return -1;
  // The cell of q, clamped into the grid: every point in a cell at ring
  // r + 1 or beyond is then at least r * h from q, inside the box or not.
  const int c[3] = {CellOf(0, q(0)), CellOf(1, q(1)), CellOf(2, q(2))};
  const int max_dim = std::max(dims_[0], std::max(dims_[1], dims_[2]));
  const int max_ring =
      std::min(max_dim, static_cast<int>(std::ceil(max_distance * inv_cell_size_)));
  int best = -1;
  double best_sq = max_distance * max_distance;
  for (int r = 0; r <= max_ring; ++r) {
    SearchRing(c, r, q, &best, &best_sq);
    const double reach = r * cell_size_;
    if (best >= 0 && best_sq <= reach * reach) break;
  }
  if (best < 0) return -1;
  *distance_sq = best_sq;
  return index_[best];
}

}  // namespace femservo::fem

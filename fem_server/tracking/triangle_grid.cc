#include "fem_server/tracking/triangle_grid.h"

namespace femservo::fem {

TriangleGrid::TriangleGrid(int max_cells) : points_(max_cells) { box_.setEmpty(); }

void TriangleGrid::Build(const Eigen::AlignedBox3d& box, double cell_size, double margin,
                         const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN,
                         const Eigen::Matrix3Xi& triangles, const std::vector<int>& which) {
  box_ = box;
  cell_size_ = cell_size;
  margin_ = margin;
  points_.Build(box, cell_size, Eigen::Matrix3Xd(3, 0), 0);  // the cells only
  ranges_.resize(which.size());
  for (size_t w = 0; w < which.size(); ++w) {
    const int t = which[w];
    Eigen::AlignedBox3d b(p_CN.col(triangles(0, t)));
    b.extend(p_CN.col(triangles(1, t)));
    b.extend(p_CN.col(triangles(2, t)));
    CellRange& r = ranges_[w];
    for (int a = 0; a < 3; ++a) {
      r.lo[a] = points_.CellOf(a, b.min()(a) - margin);
      r.hi[a] = points_.CellOf(a, b.max()(a) + margin);
    }
  }
}

void TriangleGrid::Bin(const Eigen::Ref<const Eigen::Matrix3Xd>& points, int count) {
  points_.Build(box_, cell_size_, points, count);
}

}  // namespace femservo::fem

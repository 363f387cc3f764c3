#include "fem_server/tracking/closest_triangles.h"

#include <algorithm>
#include <limits>

namespace femservo::fem {

void ClosestTriangles::Run(const PackedTriangles& triangles, const TriangleGrid& grid,
                           double bound_sq) {
  const UniformGrid& points = grid.points();
  const int n = points.num_points();
  best_sq_.assign(static_cast<size_t>(n), bound_sq);
  slot_.assign(static_cast<size_t>(n), -1);
  inside_.assign(static_cast<size_t>(n), 0);
  if (bound_.size() < static_cast<size_t>(n)) bound_.resize(static_cast<size_t>(n));
  num_deferred_ = 0;
  for (int k = 0; k < triangles.size(); ++k) {
    const TriangleGrid::CellRange& r = grid.range(k);
    for (int cz = r.lo[2]; cz <= r.hi[2]; ++cz) {
      for (int cy = r.lo[1]; cy <= r.hi[1]; ++cy) {
        int begin = 0;
        int end = 0;
        points.RowPoints(r.lo[0], r.hi[0], cy, cz, &begin, &end);
        if (begin < end) SearchRow(triangles.slot(k), k, begin, end, points);
      }
    }
  }
  // Settle the deferred triangles in the order met, against the final best.
  for (int i = 0; i < num_deferred_; ++i) {
    const Deferred& d = deferred_[i];
    if (PackedTriangles::RulesOut(d.bound_sq, best_sq_[d.point])) continue;
    const Eigen::Vector3d q(points.x()[d.point], points.y()[d.point], points.z()[d.point]);
    const TrianglePoint p = triangles.Resolve(d.slot, q, false);
    const double d2 = (p.p - q).squaredNorm();
    if (d2 > best_sq_[d.point]) continue;
    best_sq_[d.point] = d2;
    slot_[d.point] = d.slot;
    inside_[d.point] = 0;
  }
}

void ClosestTriangles::SearchRow(const PackedTriangle& t, int slot, int begin, int end,
                                 const UniformGrid& points) {
  const size_t needed = static_cast<size_t>(num_deferred_ + (end - begin));
  if (deferred_.size() < needed) deferred_.resize(std::max(needed, 2 * deferred_.size()));
  if (t.degenerate) {
    for (int p = begin; p < end; ++p) deferred_[num_deferred_++] = {p, slot, 0.0};
    return;
  }
  const double* x = points.x();
  const double* y = points.y();
  const double* z = points.z();
  double* best_sq = best_sq_.data();
  int* best_slot = slot_.data();
  char* inside = inside_.data();
  double* bound = bound_.data() - begin;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  for (int p = begin; p < end; ++p) {
    const Eigen::Vector3d d(x[p] - t.a(0), y[p] - t.a(1), z[p] - t.a(2));
    const double s = t.n.dot(d);
    const double out =
        std::max(std::max(t.e_a.dot(d) + t.f_a, t.e_b.dot(d)), std::max(t.e_c.dot(d), 0.0));
    const double s2 = s * s;
    const bool take = (out == 0) & (s2 <= best_sq[p]);
    best_sq[p] = take ? s2 : best_sq[p];
    best_slot[p] = take ? slot : best_slot[p];
    inside[p] = take ? 1 : inside[p];
    bound[p] = out > 0 ? s2 + out * out : kInfinity;
  }
  // Defer, without a branch, the outside triangles that may still win.
  for (int p = begin; p < end; ++p) {
    deferred_[num_deferred_] = {p, slot, bound[p]};
    num_deferred_ += !PackedTriangles::RulesOut(bound[p], best_sq[p]);
  }
}

}  // namespace femservo::fem

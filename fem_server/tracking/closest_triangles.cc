#include "fem_server/tracking/closest_triangles.h"

#include <algorithm>
#include <cstdint>

namespace femservo::fem {
namespace {

// Two lanes of doubles, as GCC and Clang vector extensions (SSE2 on x86-64,
// NEON on AArch64, scalar code elsewhere): comparisons give all-ones masks
// and ?: selects without branches. Written as scalar code, the search
// loop's selects compiled to mispredicted branches.
typedef double Double2 __attribute__((vector_size(16)));
typedef std::int64_t Mask2 __attribute__((vector_size(16)));

}  // namespace

void ClosestTriangles::Run(const PackedTriangles& triangles, const TriangleGrid& grid,
                           double bound_sq) {
  const UniformGrid& points = grid.points();
  const int n = points.num_points();
  best_sq_.assign(static_cast<size_t>(n), bound_sq);
  slot_.assign(static_cast<size_t>(n), -1);
  inside_.assign(static_cast<size_t>(n), 0);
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
  // One record per point, plus one written and dropped for a last single point.
  const size_t needed = static_cast<size_t>(num_deferred_ + (end - begin) + 1);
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
  Deferred* deferred = deferred_.data();
  // Points p and q (q = p + 1, or q = p for a last single point) in the two
  // lanes; lane 1 is stored first so that lane 0 wins when q = p.
  auto search = [&](int p, int q) {
    const Double2 dx = Double2{x[p], x[q]} - t.a(0);
    const Double2 dy = Double2{y[p], y[q]} - t.a(1);
    const Double2 dz = Double2{z[p], z[q]} - t.a(2);
    const Double2 s = t.n(0) * dx + t.n(1) * dy + t.n(2) * dz;
    const Double2 o_a = t.e_a(0) * dx + t.e_a(1) * dy + t.e_a(2) * dz + t.f_a;
    const Double2 o_b = t.e_b(0) * dx + t.e_b(1) * dy + t.e_b(2) * dz;
    const Double2 o_c = t.e_c(0) * dx + t.e_c(1) * dy + t.e_c(2) * dz;
    Double2 out = o_a > o_b ? o_a : o_b;
    out = out > o_c ? out : o_c;
    const Mask2 outside = out > 0.0;
    const Double2 s2 = s * s;
    const Double2 best = {best_sq[p], best_sq[q]};
    const Mask2 take = ~outside & (s2 <= best);
    const Double2 now = take ? s2 : best;
    const Double2 bound = s2 + out * out;
    const Mask2 defer = outside & (bound <= now * (1 + PackedTriangles::kRelativeSlack) +
                                               PackedTriangles::kAbsoluteSlackSq);
    best_sq[q] = now[1];
    best_sq[p] = now[0];
    best_slot[q] += (slot - best_slot[q]) & static_cast<int>(take[1]);
    best_slot[p] += (slot - best_slot[p]) & static_cast<int>(take[0]);
    inside[q] |= static_cast<char>(take[1] & 1);
    inside[p] |= static_cast<char>(take[0] & 1);
    deferred[num_deferred_] = {p, slot, bound[0]};
    num_deferred_ += static_cast<int>(defer[0] & 1);
    deferred[num_deferred_] = {q, slot, bound[1]};
    num_deferred_ += static_cast<int>(defer[1] & 1) & static_cast<int>(q != p);
  };
  int p = begin;
  for (; p + 1 < end; p += 2) search(p, p + 1);
  if (p < end) search(p, p);
}

}  // namespace femservo::fem

#include "fem_server/tracking/closest_triangles.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace femservo::fem {
namespace {

// Two lanes of doubles, as GCC and Clang vector extensions (SSE2 on x86-64,
// NEON on AArch64, scalar code elsewhere): comparisons give all-ones masks
// and ?: selects without branches. Written as scalar code, the search
// loop's selects compiled to mispredicted branches.
typedef double Double2 __attribute__((vector_size(16)));
typedef std::int64_t Mask2 __attribute__((vector_size(16)));

Double2 Splat(double v) { return Double2{v, v}; }

}  // namespace

void ClosestTriangles::Run(const PackedTriangles& triangles, const TriangleGrid& grid,
                           const UniformGrid& points, double bound_sq) {
  const int n = points.num_points();
  best_sq_.assign(static_cast<size_t>(n), bound_sq);
  slot_.assign(static_cast<size_t>(n), -1.0);
  walked_.assign(static_cast<size_t>(n), 0);
  num_deferred_ = 0;
  for (int k = 0; k < triangles.size(); ++k) {
    SearchTriangle(triangles.slot(k), k, grid.range(k), points);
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
    walked_[d.point] = 1;
  }
}

void ClosestTriangles::SearchTriangle(const PackedTriangle& t, int slot,
                                      const TriangleGrid::CellRange& range,
                                      const UniformGrid& points) {
  const double* x = points.x();
  const double* y = points.y();
  const double* z = points.z();
  double* best_sq = best_sq_.data();
  double* best_slot = slot_.data();
  // Locals, so that the stores below do not force the coefficients to be
  // reloaded (the compiler cannot tell they do not alias `t`).
  const Double2 a_x = Splat(t.a(0)), a_y = Splat(t.a(1)), a_z = Splat(t.a(2));
  const Double2 n_x = Splat(t.n(0)), n_y = Splat(t.n(1)), n_z = Splat(t.n(2));
  const Double2 ea_x = Splat(t.e_a(0)), ea_y = Splat(t.e_a(1)), ea_z = Splat(t.e_a(2));
  const Double2 eb_x = Splat(t.e_b(0)), eb_y = Splat(t.e_b(1)), eb_z = Splat(t.e_b(2));
  const Double2 ec_x = Splat(t.e_c(0)), ec_y = Splat(t.e_c(1)), ec_z = Splat(t.e_c(2));
  const Double2 f_a = Splat(t.f_a);
  const Double2 zero = Splat(0.0);
  const Double2 this_slot = Splat(slot);
  const bool degenerate = t.degenerate;
  // One step for the points in the lanes of (px, py, pz): updates *best
  // and *best_slot in place, returns the deferral mask and the bounds.
  auto search = [&](Double2 px, Double2 py, Double2 pz, Double2* best, Double2* best_k,
                    Double2* bound) {
    const Double2 dx = px - a_x;
    const Double2 dy = py - a_y;
    const Double2 dz = pz - a_z;
    const Double2 s = n_x * dx + n_y * dy + n_z * dz;
    const Double2 o_a = ea_x * dx + ea_y * dy + ea_z * dz + f_a;
    const Double2 o_b = eb_x * dx + eb_y * dy + eb_z * dz;
    const Double2 o_c = ec_x * dx + ec_y * dy + ec_z * dz;
    Double2 out = o_a > o_b ? o_a : o_b;
    out = out > o_c ? out : o_c;
    const Mask2 outside = out > zero;
    const Double2 s2 = s * s;
    const Mask2 take = ~outside & (s2 <= *best);
    *best = take ? s2 : *best;
    *best_k = take ? this_slot : *best_k;
    *bound = s2 + out * out;
    return outside & (*bound <= *best * (1 + PackedTriangles::kRelativeSlack) +
                                    PackedTriangles::kAbsoluteSlackSq);
  };
  int num_deferred = num_deferred_;
  for (int cz = range.lo[2]; cz <= range.hi[2]; ++cz) {
    for (int cy = range.lo[1]; cy <= range.hi[1]; ++cy) {
      int begin = 0;
      int end = 0;
      points.RowPoints(range.lo[0], range.hi[0], cy, cz, &begin, &end);
      if (begin == end) continue;
      const size_t needed = static_cast<size_t>(num_deferred + (end - begin));
      if (deferred_.size() < needed) deferred_.resize(std::max(needed, 2 * deferred_.size()));
      Deferred* deferred = deferred_.data();
      if (degenerate) {  // no plane, no bound: all deferred
        for (int p = begin; p < end; ++p) deferred[num_deferred++] = {p, slot, 0.0};
        continue;
      }
      int p = begin;
      for (; p + 1 < end; p += 2) {  // two neighbours: plain unaligned loads
        Double2 px, py, pz, best, best_k, bound;
        std::memcpy(&px, x + p, sizeof px);
        std::memcpy(&py, y + p, sizeof py);
        std::memcpy(&pz, z + p, sizeof pz);
        std::memcpy(&best, best_sq + p, sizeof best);
        std::memcpy(&best_k, best_slot + p, sizeof best_k);
        const Mask2 defer = search(px, py, pz, &best, &best_k, &bound);
        std::memcpy(best_sq + p, &best, sizeof best);
        std::memcpy(best_slot + p, &best_k, sizeof best_k);
        // Deferral without a branch: write the record, count it if it defers.
        deferred[num_deferred] = {p, slot, bound[0]};
        num_deferred += static_cast<int>(defer[0] & 1);
        deferred[num_deferred] = {p + 1, slot, bound[1]};
        num_deferred += static_cast<int>(defer[1] & 1);
      }
      if (p < end) {  // a last single point, in both lanes
        Double2 best = Splat(best_sq[p]);
        Double2 best_k = Splat(best_slot[p]);
        Double2 bound;
        const Mask2 defer = search(Splat(x[p]), Splat(y[p]), Splat(z[p]), &best, &best_k, &bound);
        best_sq[p] = best[0];
        best_slot[p] = best_k[0];
        deferred[num_deferred] = {p, slot, bound[0]};
        num_deferred += static_cast<int>(defer[0] & 1);
      }
    }
  }
  num_deferred_ = num_deferred;
}

}  // namespace femservo::fem

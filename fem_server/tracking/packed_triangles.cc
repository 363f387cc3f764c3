#include "fem_server/tracking/packed_triangles.h"

#include <Eigen/Geometry>
#include <cmath>

namespace femservo::fem {
namespace {

// Below this squared sine of the angle at corner a the dual basis loses
// digits: such a triangle counts as degenerate and takes the exact walk.
constexpr double kMinSineSq = 1e-8;

}  // namespace

PackedTriangles::PackedTriangles(int num_triangles)
    : slots_(static_cast<size_t>(std::max(0, num_triangles))),
      slot_of_(static_cast<size_t>(std::max(0, num_triangles)), -1) {}

void PackedTriangles::Pack(const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN,
                           const Eigen::Matrix3Xi& triangles, const std::vector<int>& which) {
  for (int k = 0; k < size_; ++k) slot_of_[slots_[k].triangle] = -1;
  size_ = static_cast<int>(which.size());
  for (int k = 0; k < size_; ++k) {
    PackedTriangle& s = slots_[k];
    s.triangle = which[k];
    slot_of_[s.triangle] = k;
    s.a = p_CN.col(triangles(0, s.triangle));
    s.b = p_CN.col(triangles(1, s.triangle));
    s.c = p_CN.col(triangles(2, s.triangle));
    const Eigen::Vector3d ab = s.b - s.a;
    const Eigen::Vector3d ac = s.c - s.a;
    const Eigen::Vector3d cross = ab.cross(ac);
    const double ab2 = ab.squaredNorm();
    const double ac2 = ac.squaredNorm();
    const double bc2 = (s.c - s.b).squaredNorm();
    const double den = cross.squaredNorm();  // = ab2 ac2 - (ab . ac)^2
    s.degenerate = !(den > kMinSineSq * ab2 * ac2) || !(bc2 > 0);
    if (s.degenerate) {
      // Unused, but read by branch-free loops: zeros keep them harmless.
      s.n = s.e_a = s.e_b = s.e_c = s.g_b = s.g_c = Eigen::Vector3d::Zero();
      s.f_a = 0;
      continue;
    }
    const double twice_area = std::sqrt(den);
    const double ab_ac = ab.dot(ac);
    s.n = cross / twice_area;
    // Dual basis: g_b . ab = 1, g_b . ac = 0, g_c . ab = 0, g_c . ac = 1, both in the plane.
    s.g_b = (ac2 * ab - ab_ac * ac) / den;
    s.g_c = (ab2 * ac - ab_ac * ab) / den;
    // Heights of the corners over their opposite edges; o_j = -beta_j h_j.
    const double h_a = twice_area / std::sqrt(bc2);
    const double h_b = twice_area / std::sqrt(ac2);
    const double h_c = twice_area / std::sqrt(ab2);
    s.e_a = h_a * (s.g_b + s.g_c);  // beta_a = 1 - (g_b + g_c) . d
    s.f_a = -h_a;
    s.e_b = -h_b * s.g_b;
    s.e_c = -h_c * s.g_c;
  }
}

bool PackedTriangles::Offer(int k, const Eigen::Vector3d& q, double* best_sq, bool* inside) const {
  const PackedTriangle& t = slots_[k];
  if (!t.degenerate) {
    const Eigen::Vector3d d = q - t.a;
    const double s = t.n.dot(d);
    const double out =
        std::max(std::max(t.e_a.dot(d) + t.f_a, t.e_b.dot(d)), std::max(t.e_c.dot(d), 0.0));
    if (RulesOut(s * s + out * out, *best_sq)) return false;
    if (out == 0) {  // inside: the projection, at squared distance s^2
      if (s * s > *best_sq) return false;
      *best_sq = s * s;
      *inside = true;
      return true;
    }
  }
  const TrianglePoint p = ClosestPointOnTriangle(q, t.a, t.b, t.c);
  const double d2 = (p.p - q).squaredNorm();
  if (d2 > *best_sq) return false;
  *best_sq = d2;
  *inside = false;
  return true;
}

}  // namespace femservo::fem

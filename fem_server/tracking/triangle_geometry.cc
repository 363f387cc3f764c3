#include "fem_server/tracking/triangle_geometry.h"

namespace femservo::fem {

TrianglePoint ClosestPointOnTriangle(const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                                     const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Walk the Voronoi regions of the triangle's features: vertex a, b, c,
  // edges ab, ac, bc, then the face (barycentrics from the edge-region tests).
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d aq = q - a;
  const double d1 = ab.dot(aq);
  const double d2 = ac.dot(aq);
  if (d1 <= 0 && d2 <= 0) return {a, Eigen::Vector3d(1, 0, 0)};

  const Eigen::Vector3d bq = q - b;
  const double d3 = ab.dot(bq);
  const double d4 = ac.dot(bq);
  if (d3 >= 0 && d4 <= d3) return {b, Eigen::Vector3d(0, 1, 0)};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double den = d1 - d3;
    const double t = den > 0 ? d1 / den : 0.0;
    return {a + t * ab, Eigen::Vector3d(1 - t, t, 0)};
  }

  const Eigen::Vector3d cq = q - c;
  const double d5 = ab.dot(cq);
  const double d6 = ac.dot(cq);
  if (d6 >= 0 && d5 <= d6) return {c, Eigen::Vector3d(0, 0, 1)};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double den = d2 - d6;
    const double t = den > 0 ? d2 / den : 0.0;
    return {a + t * ac, Eigen::Vector3d(1 - t, 0, t)};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double den = (d4 - d3) + (d5 - d6);
    const double t = den > 0 ? (d4 - d3) / den : 0.0;
    return {b + t * (c - b), Eigen::Vector3d(0, 1 - t, t)};
  }

  const double sum = va + vb + vc;
  if (!(sum > 0)) return {a, Eigen::Vector3d(1, 0, 0)};  // degenerate: no face region
  const double v = vb / sum;
  const double w = vc / sum;
  return {a + v * ab + w * ac, Eigen::Vector3d(1 - v - w, v, w)};
}

}  // namespace femservo::fem

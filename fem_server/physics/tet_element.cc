#include "fem_server/physics/tet_element.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace femservo::fem {
namespace {

Eigen::Matrix3d SvdRotation(const Eigen::Matrix3d& f) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(f, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  if ((u * v.transpose()).determinant() < 0.0) u.col(2) = -u.col(2);  // smallest singular value
  return u * v.transpose();
}

Eigen::Matrix3d GramSchmidtFrame(const Eigen::Matrix3d& d) {
  Eigen::Matrix3d g;
  g.col(0) = d.col(0).normalized();
  g.col(2) = d.col(0).cross(d.col(1)).normalized();
  g.col(1) = g.col(2).cross(g.col(0));
  return g;
}

}  // namespace

TetRest MakeTetRest(const Eigen::Ref<const Eigen::Matrix<double, 3, 4>>& x_rest) {
  TetRest r;
  for (int k = 0; k < 3; ++k) r.dm.col(k) = x_rest.col(k + 1) - x_rest.col(0);
  r.volume = r.dm.determinant() / 6.0;
  if (!(r.volume > 0.0)) {
    std::ostringstream os;
    os << "MakeTetRest: rest volume " << r.volume << " m^3 is not > 0 (inverted or degenerate tet)";
    throw std::invalid_argument(os.str());
  }
  r.dm_inv = r.dm.inverse();
  // F = Ds Dm^-1 = sum_i x_i b_i^T: b_1..b_3 are the rows of Dm^-1, b_0 = -sum.
  r.grad.rightCols<3>() = r.dm_inv.transpose();
  r.grad.col(0) = -r.grad.rightCols<3>().rowwise().sum();
  return r;
}

Eigen::Matrix3d PolarRotation(const Eigen::Matrix3d& f) {
  // Newton iteration R <- (g R + R^-T / g) / 2 (Higham 1986), R^-T from the
  // cofactors [b x c, c x a, a x b] / det. Quadratic convergence: once a step
  // moves R by less than 1e-6 the error left after it is ~1e-13, below the
  // round-off of the strains that use R. Scaling g = sqrt(|R^-1|_F / |R|_F)
  // only while far from orthogonal. Written on 9 scalars: Eigen's 3x3
  // expressions took 1.7x as long (140 vs 81 ns per call, 3 iterations).
  double r[9], co[9];
  for (int i = 0; i < 9; ++i) r[i] = f.data()[i];
  for (int it = 0; it < 40; ++it) {
    const double* a = r;
    const double* b = r + 3;
    const double* c = r + 6;
    co[0] = b[1] * c[2] - b[2] * c[1];
    co[1] = b[2] * c[0] - b[0] * c[2];
    co[2] = b[0] * c[1] - b[1] * c[0];
    co[3] = c[1] * a[2] - c[2] * a[1];
    co[4] = c[2] * a[0] - c[0] * a[2];
    co[5] = c[0] * a[1] - c[1] * a[0];
    co[6] = a[1] * b[2] - a[2] * b[1];
    co[7] = a[2] * b[0] - a[0] * b[2];
    co[8] = a[0] * b[1] - a[1] * b[0];
    const double det = a[0] * co[0] + a[1] * co[1] + a[2] * co[2];
    if (!(det > 0.0)) return SvdRotation(f);
    const double inv_det = 1.0 / det;
    double change = 0.0, norm_r = 0.0, norm_inv = 0.0;
    for (int i = 0; i < 9; ++i) {
      co[i] *= inv_det;
      change = std::max(change, std::abs(r[i] - co[i]));
      norm_r += r[i] * r[i];
      norm_inv += co[i] * co[i];
    }
    if (change > 1e-2) {
      const double g = std::sqrt(std::sqrt(norm_inv / norm_r));
      const double half_g = 0.5 * g, half_inv_g = 0.5 / g;
      for (int i = 0; i < 9; ++i) r[i] = half_g * r[i] + half_inv_g * co[i];
    } else {
      for (int i = 0; i < 9; ++i) r[i] = 0.5 * (r[i] + co[i]);
      if (change < 1e-6) return Eigen::Map<const Eigen::Matrix3d>(r);
    }
  }
  return SvdRotation(f);
}

Eigen::Matrix3d GramSchmidtRotation(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dm) {
  return GramSchmidtFrame(ds) * GramSchmidtFrame(dm).transpose();
}

void EvaluateTet(const TetRest& rest, const Eigen::Ref<const Eigen::Matrix<double, 3, 4>>& x,
                 const Eigen::Vector2d& lame, RotationMethod method, TetState* s) {
  Eigen::Matrix3d ds;
  for (int k = 0; k < 3; ++k) ds.col(k) = x.col(k + 1) - x.col(0);
  const Eigen::Matrix3d f = ds * rest.dm_inv;
  s->inverted = !(f.col(0).dot(f.col(1).cross(f.col(2))) > 0.0);
  s->rotation = method == RotationMethod::kPolar ? PolarRotation(f) : GramSchmidtRotation(ds, rest.dm);
  const Eigen::Matrix3d rtf = s->rotation.transpose() * f;
  Eigen::Matrix3d eps = 0.5 * (rtf + rtf.transpose());
  eps.diagonal().array() -= 1.0;
  Eigen::Matrix3d sigma = 2.0 * lame[1] * eps;
  sigma.diagonal().array() += lame[0] * eps.trace();
  const Eigen::Matrix3d p = rest.volume * s->rotation * sigma;
  s->force.noalias() = p * rest.grad;
  s->rotated_grad.noalias() = s->rotation * rest.grad;
}

}  // namespace femservo::fem

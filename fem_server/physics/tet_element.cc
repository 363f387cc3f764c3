#include "fem_server/physics/tet_element.h"

#include "fem_server/physics/tet_kernels.h"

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
  // The Newton iteration of the element pass (tet_kernels_impl.inc): 9
  // scalars, 3 iterations at small strain (Eigen's 3x3 expressions took 1.7x
  // as long); the SVD when det F <= 0 or it does not converge.
  Eigen::Matrix3d r;
  if (tet_kernels::PolarNewton(f.data(), r.data())) return r;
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

namespace tet_kernels {

void FallbackRotation(bool gram_schmidt, const double* f, const double* ds, const double* dm, double* r) {
  Eigen::Map<Eigen::Matrix3d> out(r);
  if (gram_schmidt) {
    out = GramSchmidtRotation(Eigen::Map<const Eigen::Matrix3d>(ds), Eigen::Map<const Eigen::Matrix3d>(dm));
  } else {
    out = SvdRotation(Eigen::Map<const Eigen::Matrix3d>(f));
  }
}

}  // namespace tet_kernels
}  // namespace femservo::fem

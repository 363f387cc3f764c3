#include "fem_server/physics/dense_reference.h"

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace femservo::fem {
namespace {

std::vector<int> Dofs(const std::vector<int>& nodes) {
  std::vector<int> d;
  for (int n : nodes) {
    for (int a = 0; a < 3; ++a) d.push_back(3 * n + a);
  }
  return d;
}

Eigen::MatrixXd Select(const Eigen::MatrixXd& a, const std::vector<int>& r, const std::vector<int>& c) {
  Eigen::MatrixXd out(r.size(), c.size());
  for (size_t j = 0; j < c.size(); ++j) {
    for (size_t i = 0; i < r.size(); ++i) out(i, j) = a(r[i], c[j]);
  }
  return out;
}

// A_f and A_m of eq. (11)/(21) and, for a right-hand side b, b_f - A_fo A_oo^-1 b_o.
struct Schur {
  Eigen::MatrixXd a_f, a_m;
  Eigen::VectorXd b;
};

Schur Reduce(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const std::vector<int>& f,
             const std::vector<int>& m, const std::vector<int>& o) {
  Schur s;
  s.a_f = Select(a, f, f);
  s.a_m = Select(a, f, m);
  Eigen::VectorXd b_f(f.size()), b_o(o.size());
  for (size_t i = 0; i < f.size(); ++i) b_f[i] = b[f[i]];
  for (size_t i = 0; i < o.size(); ++i) b_o[i] = b[o[i]];
  s.b = b_f;
  if (!o.empty()) {
    const Eigen::LLT<Eigen::MatrixXd> a_oo(Select(a, o, o));
    const Eigen::MatrixXd a_fo = Select(a, f, o);
    s.a_f -= a_fo * a_oo.solve(Select(a, o, f));
    s.a_m -= a_fo * a_oo.solve(Select(a, o, m));
    s.b -= a_fo * a_oo.solve(b_o);
  }
  return s;
}

}  // namespace

Eigen::MatrixXd DenseSystemMatrix(const FemModel& model, const FemData& data, double c_m, double c_k,
                                  double c_e) {
  const int n = model.num_nodes();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int i = 0; i < n; ++i) {
    for (int s = model.row_ptr(i); s < model.row_ptr(i + 1); ++s) {
      const int j = model.block_col(s);
      a.block<3, 3>(3 * i, 3 * j) = c_k * Eigen::Map<const Eigen::Matrix3d>(data.k_values.data() + 9 * s);
      a.block<3, 3>(3 * i, 3 * j).diagonal().array() += c_m * model.mass_coefficient(s);
    }
    a.block<3, 3>(3 * i, 3 * i) += c_e * data.k_ext.middleCols<3>(3 * i);
  }
  return a;
}

DenseJacobians DenseSchurReference(const FemModel& model, const FemData& data) {
  const FemParams& p = model.params();
  const double h = p.time_step;
  std::vector<int> others;
  for (int i = 0; i < model.num_nodes(); ++i) {
    if (model.node_kind(i) == NodeKind::kOther) others.push_back(i);
  }
  const std::vector<int> f = Dofs(model.partition().feature);
  const std::vector<int> m = Dofs(model.partition().manipulated);
  const std::vector<int> o = Dofs(others);
  const Eigen::Map<const Eigen::VectorXd> b(data.b_D.data(), data.b_D.size());
  Eigen::VectorXd v_m(m.size()), v_f(f.size());
  for (size_t i = 0; i < m.size(); ++i) v_m[i] = data.v.data()[m[i]];
  for (size_t i = 0; i < f.size(); ++i) v_f[i] = data.v.data()[f[i]];

  DenseJacobians out;
  const Eigen::MatrixXd a_d =
      DenseSystemMatrix(model, data, 1.0 + h * p.rayleigh_mass, h * p.rayleigh_stiffness + h * h, h * h);
  const Schur d = Reduce(a_d, b, f, m, o);
  const Eigen::PartialPivLU<Eigen::MatrixXd> a_f(d.a_f);
  out.J_D = -a_f.solve(d.a_m * data.J);                  // eq. (25)
  out.gamma = a_f.solve(d.b + d.a_m * v_m) + v_f;         // eq. (22)
  const Eigen::MatrixXd k = DenseSystemMatrix(model, data, 0.0, 1.0, 0.0);  // K_el only, as the sparse path
  const Schur s = Reduce(k, b, f, m, o);
  out.J_S = -Eigen::PartialPivLU<Eigen::MatrixXd>(s.a_f).solve(s.a_m * data.J);  // eq. (11)
  return out;
}

}  // namespace femservo::fem

#include "fem_server/physics/quasi_static_solve.h"

#include <algorithm>
#include <array>

#include "fem_server/physics/free_system.h"

namespace femservo::fem {
namespace {

constexpr int kCols = 6;

bool SolveDirect(const FemModel& model, FemData* data) {
  ++data->quasi_static_direct;
  data->quasi_static_iterations = -1;
  data->js_warm = false;
  if (!FactorFreeBlock(model, *data, 0.0, 1.0, 0.0, &data->factor_s, data->worker.get())) return false;
  data->js_x = data->rhs_s;
  data->factor_s.Solve(data->js_x.data(), static_cast<int>(data->js_x.rows()), kCols, data->worker.get());
  if (!data->js_x.allFinite()) return false;
  data->js_warm = true;
  return true;
}

// z's leading columns = the active columns of r (about half of them on a
// moving model: the others are within tolerance from the start), solved in
// place with A_D's factor. Returns how many; cols lists them.
int PreconditionActive(FemData* data, const std::array<bool, kCols>& active, std::array<int, kCols>* cols) {
  int k = 0;
  for (int c = 0; c < kCols; ++c) {
    if (!active[c]) continue;
    data->js_z.col(k) = data->js_r.col(c);
    (*cols)[k++] = c;
  }
  const int n = static_cast<int>(data->js_z.rows());
  if (k > 0) data->factor_d.Solve(data->js_z.data(), n, k, data->worker.get());
  return k;
}

// Preconditioned CG on K X = B from X = js_x, one system per column, the
// active columns' preconditioner solves batched. False if a column did not
// converge (or K showed a direction of non-positive curvature).
bool SolvePcg(const FemModel& model, FemData* data, const QuasiStaticSolveOptions& options) {
  const Eigen::MatrixXd& b = data->rhs_s;
  Eigen::MatrixXd& x = data->js_x;
  Eigen::MatrixXd& r = data->js_r;
  const Eigen::MatrixXd& z = data->js_z;
  Eigen::MatrixXd& p = data->js_p;
  Eigen::MatrixXd& q = data->js_q;
  std::array<double, kCols> limit{}, rz{};
  std::array<bool, kCols> active{};
  std::array<int, kCols> cols{};
  MultiplyFreeStiffness(model, data->k_values, x, &r);
  r = b - r;
  for (int c = 0; c < kCols; ++c) {
    limit[c] = options.tolerance * b.col(c).norm();
    active[c] = r.col(c).norm() > limit[c];
  }
  data->quasi_static_iterations = 0;
  int k = PreconditionActive(data, active, &cols);
  if (k == 0) return true;
  for (int i = 0; i < k; ++i) {
    p.col(cols[i]) = z.col(i);
    rz[cols[i]] = r.col(cols[i]).dot(z.col(i));
  }
  for (int it = 1; it <= options.max_iterations; ++it) {
    data->quasi_static_iterations = it;
    MultiplyFreeStiffness(model, data->k_values, p, &q);
    for (int c = 0; c < kCols; ++c) {
      if (!active[c]) continue;
      const double pq = p.col(c).dot(q.col(c));
      if (!(pq > 0.0) || !(rz[c] > 0.0)) return false;
      const double alpha = rz[c] / pq;
      x.col(c) += alpha * p.col(c);
      r.col(c) -= alpha * q.col(c);
      active[c] = r.col(c).norm() > limit[c];
    }
    if (std::find(active.begin(), active.end(), true) == active.end()) return x.allFinite();
    if (it == options.max_iterations) break;
    k = PreconditionActive(data, active, &cols);
    for (int i = 0; i < k; ++i) {
      const int c = cols[i];
      const double rz_next = r.col(c).dot(z.col(i));
      p.col(c) = z.col(i) + (rz_next / rz[c]) * p.col(c);
      rz[c] = rz_next;
    }
  }
  return false;
}

}  // namespace

bool SolveQuasiStatic(const FemModel& model, FemData* data, const QuasiStaticSolveOptions& options) {
  data->quasi_static = false;
  bool ok = false;
  if (options.warm_start && data->js_warm && data->factor_d.valid()) ok = SolvePcg(model, data, options);
  if (!ok && !SolveDirect(model, data)) return false;
  for (int k = 0; k < model.num_features(); ++k) {
    data->J_S.middleRows<3>(3 * k) = -data->js_x.block<3, 6>(3 * model.feature_free_index(k), 0);
  }
  data->quasi_static = true;
  return true;
}

}  // namespace femservo::fem

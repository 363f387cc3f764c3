#pragma once
/// @file
/// Preconditioned conjugate gradients on A X = B for a few columns at once,
/// one CG per column, with the products and the preconditioner solves of
/// the columns still active batched: the step's linear systems share A and
/// a factor, and a warm start leaves some columns within tolerance from the
/// start (quasi_static_solve.h).

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace femservo::fem {

/// At most this many columns.
inline constexpr int kBlockPcgMaxCols = 7;

/// Work arrays, rows x cols (<= kBlockPcgMaxCols), allocated once.
struct BlockPcgWorkspace {
  BlockPcgWorkspace() = default;
  BlockPcgWorkspace(int rows, int cols)
      : r(Eigen::MatrixXd::Zero(rows, cols)),
        z(Eigen::MatrixXd::Zero(rows, cols)),
        p(Eigen::MatrixXd::Zero(rows, cols)),
        packed_p(Eigen::MatrixXd::Zero(rows, cols)),
        packed_q(Eigen::MatrixXd::Zero(rows, cols)) {}
  Eigen::MatrixXd r, z, p, packed_p, packed_q;
};

struct BlockPcgResult {
  /// CG iterations (0: every column was within tolerance at the start).
  int iterations = 0;
  /// Every column reached |A x_c - b_c| <= tolerance * scale[c], finite.
  bool converged = false;
};

/// CG on A x_c = b_c for each column c of b (1..kBlockPcgMaxCols columns),
/// from the x given. Column c is converged when |r_c| <= tolerance *
/// scale[c]. multiply(in, out) sets out = A in, and precondition(z) solves
/// M z = z in place, for any number k of columns (n x k blocks): multiply
/// first with all columns (the start's residual), then both with the
/// columns not yet converged only. Stops after max_iterations, or as
/// soon as A or M shows a direction of non-positive curvature (then not
/// converged). Allocates nothing. Throws std::invalid_argument if b has no
/// column or more than kBlockPcgMaxCols, or x or the workspace another shape.
template <typename Multiply, typename Precondition>
BlockPcgResult BlockPcg(const Eigen::MatrixXd& b, const std::array<double, kBlockPcgMaxCols>& scale,
                        double tolerance, int max_iterations, Multiply&& multiply, Precondition&& precondition,
                        Eigen::MatrixXd* x, BlockPcgWorkspace* ws) {
  const int cols = static_cast<int>(b.cols());
  if (cols < 1 || cols > kBlockPcgMaxCols || x->rows() != b.rows() || x->cols() != cols ||
      ws->r.rows() != b.rows() || ws->r.cols() < cols) {
    throw std::invalid_argument("BlockPcg: b is " + std::to_string(b.rows()) + " x " + std::to_string(cols) +
                                ", x " + std::to_string(x->rows()) + " x " + std::to_string(x->cols()) +
                                ", workspace " + std::to_string(ws->r.rows()) + " x " +
                                std::to_string(ws->r.cols()) + ": expected 1 to " +
                                std::to_string(kBlockPcgMaxCols) + " columns, x as b, a workspace as wide");
  }
  Eigen::MatrixXd& r = ws->r;
  Eigen::MatrixXd& z = ws->z;
  Eigen::MatrixXd& p = ws->p;
  std::array<double, kBlockPcgMaxCols> limit{}, rz{};
  std::array<bool, kBlockPcgMaxCols> active{};
  std::array<int, kBlockPcgMaxCols> which{};
  BlockPcgResult result;
  multiply(*x, r.leftCols(cols));
  r.leftCols(cols) = b - r.leftCols(cols);
  for (int c = 0; c < cols; ++c) {
    limit[c] = tolerance * scale[c];
    active[c] = !(r.col(c).norm() <= limit[c]);
  }
  // z's leading k columns = M^-1 r of the active columns, listed in which.
  auto precondition_active = [&]() {
    int k = 0;
    for (int c = 0; c < cols; ++c) {
      if (!active[c]) continue;
      z.col(k) = r.col(c);
      which[k++] = c;
    }
    if (k > 0) precondition(z.leftCols(k));
    return k;
  };
  int k = precondition_active();
  if (k == 0) {
    result.converged = x->allFinite();
    return result;
  }
  for (int i = 0; i < k; ++i) {
    p.col(which[i]) = z.col(i);
    rz[which[i]] = r.col(which[i]).dot(z.col(i));
  }
  for (int it = 1; it <= max_iterations; ++it) {
    result.iterations = it;
    for (int i = 0; i < k; ++i) ws->packed_p.col(i) = p.col(which[i]);
    multiply(ws->packed_p.leftCols(k), ws->packed_q.leftCols(k));
    for (int i = 0; i < k; ++i) {
      const int c = which[i];
      const double pq = p.col(c).dot(ws->packed_q.col(i));
      if (!(pq > 0.0) || !(rz[c] > 0.0)) return result;
      const double alpha = rz[c] / pq;
      x->col(c) += alpha * p.col(c);
      r.col(c) -= alpha * ws->packed_q.col(i);
      active[c] = !(r.col(c).norm() <= limit[c]);
    }
    if (std::find(active.begin(), active.begin() + cols, true) == active.begin() + cols) {
      result.converged = x->allFinite();
      return result;
    }
    if (it == max_iterations) break;
    k = precondition_active();
    for (int i = 0; i < k; ++i) {
      const int c = which[i];
      const double rz_next = r.col(c).dot(z.col(i));
      p.col(c) = z.col(i) + (rz_next / rz[c]) * p.col(c);
      rz[c] = rz_next;
    }
  }
  return result;
}

}  // namespace femservo::fem

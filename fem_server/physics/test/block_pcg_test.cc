// BlockPcg on small dense SPD systems: each column to its tolerance, only
// the columns not yet converged passed on, breakdown reported.
#include "fem_server/physics/block_pcg.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/QR>

namespace femservo::fem {
namespace {

// An SPD matrix with eigenvalues spread over [1, 100].
Eigen::MatrixXd SpdMatrix(int n, unsigned seed) {
  std::srand(seed);
  const Eigen::MatrixXd q = Eigen::MatrixXd::Random(n, n).householderQr().householderQ();
  Eigen::VectorXd eig = Eigen::VectorXd::LinSpaced(n, 1.0, 100.0);
  return q * eig.asDiagonal() * q.transpose();
}

std::array<double, kBlockPcgMaxCols> Norms(const Eigen::MatrixXd& b) {
  std::array<double, kBlockPcgMaxCols> s{};
  for (int c = 0; c < b.cols(); ++c) s[c] = b.col(c).norm();
  return s;
}

TEST(BlockPcg, EachColumnReachesItsToleranceAndConvergedColumnsDropOut) {
  const int n = 40;
  const Eigen::MatrixXd a = SpdMatrix(n, 3);
  const Eigen::LLT<Eigen::MatrixXd> direct(a);  // exact solution, for the check
  // Preconditioner: A with its off-diagonal part damped (a close, not exact, M).
  Eigen::MatrixXd m = 0.8 * a;
  m.diagonal() = a.diagonal();
  const Eigen::LLT<Eigen::MatrixXd> m_llt(m);
  Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 5);
  const Eigen::MatrixXd exact = direct.solve(b);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, 5);
  x.col(2) = exact.col(2);  // converged from the start: never passed on
  BlockPcgWorkspace ws(n, 5);
  std::vector<int> widths;
  const BlockPcgResult result = BlockPcg(
      b, Norms(b), 1e-10, 200,
      [&](const Eigen::Ref<const Eigen::MatrixXd>& in, Eigen::Ref<Eigen::MatrixXd> out) {
        widths.push_back(static_cast<int>(in.cols()));
        out = a * in;
      },
      [&](Eigen::Ref<Eigen::MatrixXd> z) { z = m_llt.solve(Eigen::MatrixXd(z)); }, &x, &ws);
  ASSERT_TRUE(result.converged);
  EXPECT_GT(result.iterations, 1);
  for (int c = 0; c < 5; ++c) {
    EXPECT_LE((a * x.col(c) - b.col(c)).norm(), 1e-10 * b.col(c).norm()) << "column " << c;
    EXPECT_LT((x.col(c) - exact.col(c)).norm(), 1e-7 * exact.col(c).norm()) << "column " << c;
  }
  ASSERT_GE(widths.size(), 2u);
  EXPECT_EQ(widths.front(), 5);  // the start's residual: every column
  EXPECT_EQ(widths[1], 4);       // column 2 was within tolerance
  for (size_t i = 1; i + 1 < widths.size(); ++i) EXPECT_GE(widths[i], widths[i + 1]);
}

TEST(BlockPcg, StopsAtMaxIterationsAndOnIndefiniteMatrices) {
  const int n = 30;
  const Eigen::MatrixXd a = SpdMatrix(n, 7);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);
  auto identity = [](Eigen::Ref<Eigen::MatrixXd>) {};
  BlockPcgWorkspace ws(n, 3);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, 3);
  auto times_a = [&](const Eigen::Ref<const Eigen::MatrixXd>& in, Eigen::Ref<Eigen::MatrixXd> out) { out = a * in; };
  BlockPcgResult result = BlockPcg(b, Norms(b), 1e-12, 2, times_a, identity, &x, &ws);
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.iterations, 2);
  // -A: the first step's curvature is negative.
  x.setZero();
  auto times_minus_a = [&](const Eigen::Ref<const Eigen::MatrixXd>& in, Eigen::Ref<Eigen::MatrixXd> out) {
    out = -a * in;
  };
  result = BlockPcg(b, Norms(b), 1e-12, 50, times_minus_a, identity, &x, &ws);
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.iterations, 1);
  // Shapes it cannot take.
  Eigen::MatrixXd wide = Eigen::MatrixXd::Zero(n, kBlockPcgMaxCols + 1), narrow_x(n, 2);
  EXPECT_THROW(BlockPcg(wide, Norms(b), 1e-8, 5, times_a, identity, &wide, &ws), std::invalid_argument);
  EXPECT_THROW(BlockPcg(b, Norms(b), 1e-8, 5, times_a, identity, &narrow_x, &ws), std::invalid_argument);
  BlockPcgWorkspace small(n, 2);
  EXPECT_THROW(BlockPcg(b, Norms(b), 1e-8, 5, times_a, identity, &x, &small), std::invalid_argument);
  // A start already within tolerance: no iteration, converged.
  x = a.llt().solve(b);
  result = BlockPcg(b, Norms(b), 1e-8, 50, times_a, identity, &x, &ws);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.iterations, 0);
}

}  // namespace
}  // namespace femservo::fem

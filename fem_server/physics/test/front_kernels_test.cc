#include "fem_server/physics/front_kernels.h"

#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "fem_server/physics/cpu_features.h"

namespace femservo::fem {
namespace {

using FactorFn = bool (*)(int, int, double*, double*);
using ForwardFn = void (*)(int, int, const double*, double*, int, int, double*);
using BackwardFn = void (*)(int, int, const double*, double*, int, int, const double*);

// One front of nr rows, nc columns of a random SPD matrix A: the panel must
// hold A's Cholesky columns, f22 -L21 L21^T (the Schur complement less
// A22; f22 starts as NaN, which must not be read), and the two solve
// halves must give L11^-1 and L11^-T with the rows below, for sizes that hit
// every remainder of the 8 x 4 tiles.
void CheckFront(FactorFn factor, ForwardFn forward, BackwardFn backward, int nr, int nc, int k) {
  std::srand(nr * 131 + nc);
  const Eigen::MatrixXd r = Eigen::MatrixXd::Random(nr, nr);
  const Eigen::MatrixXd a = r * r.transpose() + nr * Eigen::MatrixXd::Identity(nr, nr);
  const Eigen::MatrixXd l_ref = a.llt().matrixL();
  const int nb = nr - nc;
  Eigen::MatrixXd panel = a.leftCols(nc);
  Eigen::MatrixXd f22 = Eigen::MatrixXd::Constant(nb, nb, std::numeric_limits<double>::quiet_NaN());
  ASSERT_TRUE(factor(nr, nc, panel.data(), f22.data()));
  const Eigen::MatrixXd l_panel = l_ref.leftCols(nc);
  EXPECT_LT((panel.triangularView<Eigen::Lower>().toDenseMatrix() - l_panel).norm(), 1e-12 * l_panel.norm());
  const Eigen::MatrixXd l22 = l_ref.bottomRightCorner(nb, nb);
  const Eigen::MatrixXd own = l22 * l22.transpose() - a.bottomRightCorner(nb, nb);
  const Eigen::MatrixXd f22_lower = f22.triangularView<Eigen::Lower>().toDenseMatrix();
  EXPECT_LE((f22_lower - own.triangularView<Eigen::Lower>().toDenseMatrix()).norm(), 1e-12 * a.norm());

  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(nc, k);
  Eigen::MatrixXd x = b;
  Eigen::MatrixXd g(std::max(1, nb), k);
  forward(nr, nc, panel.data(), x.data(), nc, k, g.data());
  const Eigen::MatrixXd l11 = l_ref.topLeftCorner(nc, nc);
  const Eigen::MatrixXd y = l11.triangularView<Eigen::Lower>().solve(b);
  EXPECT_LT((x - y).norm(), 1e-12 * y.norm());
  if (nb > 0) {
    EXPECT_LT((g + l_ref.bottomLeftCorner(nb, nc) * y).norm(), 1e-12 * y.norm());
  }
  const Eigen::MatrixXd below = Eigen::MatrixXd::Random(std::max(1, nb), k);
  backward(nr, nc, panel.data(), x.data(), nc, k, below.data());
  Eigen::MatrixXd rhs = y;
  if (nb > 0) rhs -= l_ref.bottomLeftCorner(nb, nc).transpose() * below.topRows(nb);
  const Eigen::MatrixXd z = l11.transpose().triangularView<Eigen::Upper>().solve(rhs);
  EXPECT_LT((x - z).norm(), 1e-11 * z.norm());
}

void CheckAllSizes(FactorFn factor, ForwardFn forward, BackwardFn backward) {
  for (int nc : {1, 3, 4, 6, 9, 13}) {
    for (int nb : {0, 1, 3, 5, 8, 12, 16, 21, 29, 33}) {  // 16-row tiles: tails of 0, 5, 13, 1
      for (int k : {1, 6, 7}) {
        SCOPED_TRACE(::testing::Message() << "nc " << nc << " nb " << nb << " k " << k);
        CheckFront(factor, forward, backward, nc + nb, nc, k);
      }
    }
  }
}

TEST(FrontKernels, GenericMatchEigen) {
  CheckAllSizes(front::generic::FactorFront, front::generic::ForwardSupernode, front::generic::BackwardSupernode);
}

// Each ISA build on its own, where this CPU runs it (the dispatch picks one).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
TEST(FrontKernels, Avx2MatchEigen) {
  if (!CpuHasAvx2Fma()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
  CheckAllSizes(front::avx2::FactorFront, front::avx2::ForwardSupernode, front::avx2::BackwardSupernode);
}

TEST(FrontKernels, Avx512MatchEigen) {
  if (!CpuHasAvx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  CheckAllSizes(front::avx512::FactorFront, front::avx512::ForwardSupernode, front::avx512::BackwardSupernode);
}
#endif

TEST(FrontKernels, DispatchedMatchEigen) {
  CheckAllSizes(front::FactorFront, front::ForwardSupernode, front::BackwardSupernode);
}

TEST(FrontKernels, UseKernelsSwitchesBuildsAndRefusesUnknownOnes) {
  const std::string best = front::KernelName();
  EXPECT_FALSE(front::UseKernels("avx1024"));
  EXPECT_EQ(front::KernelName(), best);
  ASSERT_TRUE(front::UseKernels("generic"));
  EXPECT_STREQ(front::KernelName(), "generic");
  CheckAllSizes(front::FactorFront, front::ForwardSupernode, front::BackwardSupernode);
  ASSERT_TRUE(front::UseKernels("best"));
  EXPECT_EQ(front::KernelName(), best);
}

TEST(FrontKernels, ReportNotPositiveDefinite) {
  Eigen::MatrixXd panel = Eigen::MatrixXd::Identity(6, 3);
  panel(1, 1) = -1.0;
  Eigen::MatrixXd f22 = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_FALSE(front::generic::FactorFront(6, 3, panel.data(), f22.data()));
  panel = Eigen::MatrixXd::Identity(6, 3);
  panel(1, 1) = -1.0;
  EXPECT_FALSE(front::FactorFront(6, 3, panel.data(), f22.data()));
}

}  // namespace
}  // namespace femservo::fem

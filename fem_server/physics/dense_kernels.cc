#include "fem_server/physics/dense_kernels.h"

#include <cmath>
#include <cstddef>

extern "C" {
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info, std::size_t);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb, std::size_t, std::size_t, std::size_t, std::size_t);
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* beta, double* c, const int* ldc,
            std::size_t, std::size_t);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc, std::size_t, std::size_t);
// OpenBLAS extension; weak so that another BLAS still links.
void openblas_set_num_threads(int) __attribute__((weak));
}

namespace femservo::fem::dense {
namespace {

// Calls below this many flops use the plain loops. Measured on the 450-node
// bench (EPYC, OpenBLAS 0.3.21 Haswell kernels, -O2 SSE2 loops): always-BLAS
// was fastest (2.02 ms/step vs 2.21 with n = 16, 2.56 with n = 24), so the
// default is 0; kept for other machines and BLAS builds.
double kSmallFlops = 0.0;  // NOLINT: tunable through SetSmallKernelSize

bool PotrfSmall(int n, double* a, int lda) {
  for (int j = 0; j < n; ++j) {
    double* cj = a + static_cast<long>(j) * lda;
    for (int k = 0; k < j; ++k) {
      const double* ck = a + static_cast<long>(k) * lda;
      const double f = ck[j];
      for (int i = j; i < n; ++i) cj[i] -= f * ck[i];
    }
    if (!(cj[j] > 0.0)) return false;
    const double d = std::sqrt(cj[j]);
    const double inv = 1.0 / d;
    cj[j] = d;
    for (int i = j + 1; i < n; ++i) cj[i] *= inv;
  }
  return true;
}

}  // namespace

bool Potrf(int n, double* a, int lda) {
  if (static_cast<double>(n) * n * n < 3.0 * kSmallFlops) return PotrfSmall(n, a, lda);
  int info = 0;
  dpotrf_("L", &n, a, &lda, &info, 1);
  return info == 0;
}

void TrsmRightLowerTrans(int m, int n, const double* l, int ldl, double* b, int ldb) {
  if (static_cast<double>(m) * n * n < kSmallFlops) {
    for (int j = 0; j < n; ++j) {
      double* bj = b + static_cast<long>(j) * ldb;
      for (int k = 0; k < j; ++k) {
        const double f = l[j + static_cast<long>(k) * ldl];
        const double* bk = b + static_cast<long>(k) * ldb;
        for (int i = 0; i < m; ++i) bj[i] -= f * bk[i];
      }
      const double inv = 1.0 / l[j + static_cast<long>(j) * ldl];
      for (int i = 0; i < m; ++i) bj[i] *= inv;
    }
    return;
  }
  const double one = 1.0;
  dtrsm_("R", "L", "T", "N", &m, &n, &one, l, &ldl, b, &ldb, 1, 1, 1, 1);
}

void SyrkLowerMinus(int n, int k, const double* a, int lda, double* c, int ldc) {
  if (static_cast<double>(n) * n * k < 2.0 * kSmallFlops) {
    for (int j = 0; j < n; ++j) {
      double* cj = c + static_cast<long>(j) * ldc;
      for (int p = 0; p < k; ++p) {
        const double* ap = a + static_cast<long>(p) * lda;
        const double f = ap[j];
        for (int i = j; i < n; ++i) cj[i] -= f * ap[i];
      }
    }
    return;
  }
  const double minus_one = -1.0, one = 1.0;
  dsyrk_("L", "N", &n, &k, &minus_one, a, &lda, &one, c, &ldc, 1, 1);
}

void TrsmLeftLower(int m, int n, const double* l, int ldl, double* b, int ldb) {
  if (static_cast<double>(m) * m * n < 2.0 * kSmallFlops) {
    for (int c = 0; c < n; ++c) {
      double* bc = b + static_cast<long>(c) * ldb;
      for (int j = 0; j < m; ++j) {
        const double* lj = l + static_cast<long>(j) * ldl;
        const double x = bc[j] / lj[j];
        bc[j] = x;
        for (int i = j + 1; i < m; ++i) bc[i] -= lj[i] * x;
      }
    }
    return;
  }
  const double one = 1.0;
  dtrsm_("L", "L", "N", "N", &m, &n, &one, l, &ldl, b, &ldb, 1, 1, 1, 1);
}

void TrsmLeftLowerTrans(int m, int n, const double* l, int ldl, double* b, int ldb) {
  if (static_cast<double>(m) * m * n < 2.0 * kSmallFlops) {
    for (int c = 0; c < n; ++c) {
      double* bc = b + static_cast<long>(c) * ldb;
      for (int j = m - 1; j >= 0; --j) {
        const double* lj = l + static_cast<long>(j) * ldl;
        double s = bc[j];
        for (int i = j + 1; i < m; ++i) s -= lj[i] * bc[i];
        bc[j] = s / lj[j];
      }
    }
    return;
  }
  const double one = 1.0;
  dtrsm_("L", "L", "T", "N", &m, &n, &one, l, &ldl, b, &ldb, 1, 1, 1, 1);
}

void Gemm(bool transpose_a, int m, int n, int k, double alpha, const double* a, int lda,
          const double* b, int ldb, double beta, double* c, int ldc) {
  if (static_cast<double>(m) * n * k < 2.0 * kSmallFlops) {
    for (int j = 0; j < n; ++j) {
      double* cj = c + static_cast<long>(j) * ldc;
      const double* bj = b + static_cast<long>(j) * ldb;
      if (beta == 0.0) {
        for (int i = 0; i < m; ++i) cj[i] = 0.0;
      } else if (beta != 1.0) {
        for (int i = 0; i < m; ++i) cj[i] *= beta;
      }
      if (!transpose_a) {
        for (int p = 0; p < k; ++p) {
          const double f = alpha * bj[p];
          const double* ap = a + static_cast<long>(p) * lda;
          for (int i = 0; i < m; ++i) cj[i] += f * ap[i];
        }
      } else {
        for (int i = 0; i < m; ++i) {
          const double* ai = a + static_cast<long>(i) * lda;
          double s = 0.0;
          for (int p = 0; p < k; ++p) s += ai[p] * bj[p];
          cj[i] += alpha * s;
        }
      }
    }
    return;
  }
  dgemm_(transpose_a ? "T" : "N", "N", &m, &n, &k, &alpha, a, &lda, b, &ldb, &beta, c, &ldc, 1, 1);
}

void SetSmallKernelSize(int n) { kSmallFlops = static_cast<double>(n) * n * n; }

void SetBlasThreads(int num_threads) {
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(num_threads);
}

}  // namespace femservo::fem::dense

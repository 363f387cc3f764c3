#include "fem_server/physics/dense_kernels.h"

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

bool Potrf(int n, double* a, int lda) {
  int info = 0;
  dpotrf_("L", &n, a, &lda, &info, 1);
  return info == 0;
}

void TrsmRightLowerTrans(int m, int n, const double* l, int ldl, double* b, int ldb) {
  const double one = 1.0;
  dtrsm_("R", "L", "T", "N", &m, &n, &one, l, &ldl, b, &ldb, 1, 1, 1, 1);
}

void SyrkLowerNegated(int n, int k, const double* a, int lda, double* c, int ldc) {
  const double minus_one = -1.0, zero = 0.0;
  dsyrk_("L", "N", &n, &k, &minus_one, a, &lda, &zero, c, &ldc, 1, 1);
}

void TrsmLeftLower(int m, int n, const double* l, int ldl, double* b, int ldb) {
  const double one = 1.0;
  dtrsm_("L", "L", "N", "N", &m, &n, &one, l, &ldl, b, &ldb, 1, 1, 1, 1);
}

void TrsmLeftLowerTrans(int m, int n, const double* l, int ldl, double* b, int ldb) {
  const double one = 1.0;
  dtrsm_("L", "L", "T", "N", &m, &n, &one, l, &ldl, b, &ldb, 1, 1, 1, 1);
}

void Gemm(bool transpose_a, int m, int n, int k, double alpha, const double* a, int lda,
          const double* b, int ldb, double beta, double* c, int ldc) {
  dgemm_(transpose_a ? "T" : "N", "N", &m, &n, &k, &alpha, a, &lda, b, &ldb, &beta, c, &ldc, 1, 1);
}

void SetBlasThreads(int num_threads) {
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(num_threads);
}

}  // namespace femservo::fem::dense

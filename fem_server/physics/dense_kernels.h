#pragma once
/// @file
/// The few dense BLAS/LAPACK kernels of the supernodal Cholesky for its large
/// fronts (small ones use front_kernels.h), column-major,
/// called through the Fortran interface of the system BLAS/LAPACK (OpenBLAS on
/// Debian 12: run-time selected AVX2/AVX-512 kernels, no allocation per call
/// after its first use). All sizes are in scalars; leading dimensions >= rows.

namespace femservo::fem::dense {

/// In-place Cholesky A = L L^T of the lower triangle of the n x n matrix a.
/// Returns false if A is not (numerically) positive definite.
bool Potrf(int n, double* a, int lda);
/// B <- B L^-T (B is m x n, L is n x n lower).
void TrsmRightLowerTrans(int m, int n, const double* l, int ldl, double* b, int ldb);
/// C <- -A A^T, lower triangle (C n x n, not read; A n x k).
void SyrkLowerNegated(int n, int k, const double* a, int lda, double* c, int ldc);
/// B <- L^-1 B (L m x m lower, B m x n).
void TrsmLeftLower(int m, int n, const double* l, int ldl, double* b, int ldb);
/// B <- L^-T B (L m x m lower, B m x n).
void TrsmLeftLowerTrans(int m, int n, const double* l, int ldl, double* b, int ldb);
/// C <- alpha op(A) B + beta C, op(A) = A (m x k) or A^T (A k x m).
void Gemm(bool transpose_a, int m, int n, int k, double alpha, const double* a, int lda,
          const double* b, int ldb, double beta, double* c, int ldc);

/// Sets the number of threads of the BLAS library if it is OpenBLAS (no-op
/// otherwise). The FEM step is benchmarked with 1.
void SetBlasThreads(int num_threads);

}  // namespace femservo::fem::dense

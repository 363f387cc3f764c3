#pragma once
/// @file
/// Dense kernels of one front of the supernodal Cholesky (SupernodalFactor),
/// written for the small fronts of coarse FEM meshes, where a BLAS call costs
/// more than its flops: a left-looking panel Cholesky in column blocks of 4,
/// the Schur update of the trailing block, and the per-supernode parts of the
/// multi-RHS triangular solves. All column-major, sizes in scalars.
///
/// Built three times: with AVX-512 register tiles in the Schur update (16 rows
/// x 4 columns), with AVX2 + FMA tiles (8 rows x 4 columns), and without; the
/// first call picks by the CPU (`__builtin_cpu_supports`, which also checks
/// that the kernel saves the registers), so a default build runs on any x86-64.

#include <string>

namespace femservo::fem::front {

/// The front of a supernode: its panel l (nr x nc, ld nr: the nc x nc
/// diagonal block then the nb = nr - nc rows below) and its update block f22
/// (nb x nb, ld nb, lower triangle).
///
/// Factors the panel in place, l = [L11; L21] with L11 L11^T = A11 and
/// L21 = A21 L11^-T, then sets f22 = -L21 L21^T: the front's own part of the
/// Schur complement of eq. 20's free block, to which the caller adds the
/// children's updates (so f22 need not be zeroed first; it is not read).
/// Only lower triangles are read; entries above the diagonal of l and f22
/// may be overwritten. Returns false if A11 is not positive definite.
bool FactorFront(int nr, int nc, double* l, double* f22);

/// Forward part of L y = b for supernode columns: xs (nc x k, ld ldx)
/// <- L11^-1 xs, then g (nb x k, ld nb) = -L21 xs (to be added to the rows
/// below).
void ForwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, double* g);

/// Backward part of L^T x = y: xs <- L11^-T (xs - L21^T g), g as above
/// (gathered from the rows below).
void BackwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, const double* g);

/// "avx512", "avx2" or "generic": the kernels in use (the best this CPU
/// runs, unless UseKernels chose others).
const char* KernelName();

/// For A/B benchmarks: use the "generic", "avx2" or "avx512" build, or the
/// "best" again. False (nothing changed) when this CPU cannot run it. Not
/// for use while a factorisation runs on another thread.
bool UseKernels(const std::string& name);

// The three builds (front_kernels_avx512.cc, front_kernels_avx2.cc,
// front_kernels_generic.cc). Call avx512:: only when CpuHasAvx512(), avx2::
// only when CpuHasAvx2Fma().
namespace avx512 {
bool FactorFront(int nr, int nc, double* l, double* f22);
void ForwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, double* g);
void BackwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, const double* g);
}  // namespace avx512
namespace avx2 {
bool FactorFront(int nr, int nc, double* l, double* f22);
void ForwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, double* g);
void BackwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, const double* g);
}  // namespace avx2
namespace generic {
bool FactorFront(int nr, int nc, double* l, double* f22);
void ForwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, double* g);
void BackwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, const double* g);
}  // namespace generic

}  // namespace femservo::fem::front

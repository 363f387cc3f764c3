#pragma once
/// @file
/// The element pass's inner loop on plain arrays (no Eigen types, so that it
/// can be built for AVX2 + FMA in a file of its own without an ABI or ODR
/// clash with the rest of the program): per tet the rotation (polar by a
/// scaled Newton iteration, or Gram-Schmidt), the corotational force and the
/// rotated stiffness blocks scattered into the fixed block pattern. The
/// formulas are EvaluateTet's and TetStiffnessBlock's (tet_element.h), which
/// the tests hold it to. Tets are taken four at a time, one per SIMD lane
/// (GCC vector types; a last short group fills its spare lanes with a
/// repeat), and scattered lane by lane.

namespace femservo::fem::tet_kernels {

/// Rest data of one tet packed for the kernel (kPackedRest doubles):
/// Dm^-1 (9, column-major), the shape gradients b_0..b_3 (12, column-major
/// 3 x 4), Dm (9, column-major), the volume (1).
inline constexpr int kPackedRest = 31;

/// One call's tets and the arrays they read and write.
struct TetBatch {
  const int* list = nullptr;      ///< the tets to evaluate
  int count = 0;
  const int* tets = nullptr;      ///< 4 node indices per tet
  const double* x = nullptr;      ///< 3 per node, m
  const double* rest = nullptr;   ///< kPackedRest per tet
  const int* slots = nullptr;     ///< 16 per tet: slot of block (a, b) at 4 a + b
  double lambda = 0.0, mu = 0.0;  ///< Lame parameters, Pa
  bool gram_schmidt = false;      ///< the "large" rotation instead of polar
  double* rotations = nullptr;    ///< 9 per tet (column-major), written
  char* inverted = nullptr;       ///< 1 per tet, written
  double* f_el = nullptr;         ///< 3 per node, added to
  double* k_values = nullptr;     ///< 9 per slot (column-major), added to
};

/// Evaluates the batch; returns how many of its tets are inverted (det F <= 0).
int EvaluateTets(const TetBatch& batch);

/// Rotation of the polar decomposition of f (9, column-major) into r by the
/// Newton iteration; false (r unspecified) when det f <= 0 or it does not
/// converge, for the caller's SVD.
bool PolarNewton(const double* f, double* r);

/// "avx2" or "generic": the build EvaluateTets runs.
const char* KernelName();

// The builds (tet_kernels_avx2.cc, tet_kernels_generic.cc) and the Eigen
// fallbacks they call (tet_element.cc).
namespace avx2 {
int EvaluateTets(const TetBatch& batch);
}  // namespace avx2
namespace generic {
int EvaluateTets(const TetBatch& batch);
bool PolarNewton(const double* f, double* r);
}  // namespace generic
/// SVD polar rotation (det f <= 0 or slow convergence) or the Gram-Schmidt
/// rotation from ds and dm, into r; all 9 doubles column-major.
void FallbackRotation(bool gram_schmidt, const double* f, const double* ds, const double* dm, double* r);

}  // namespace femservo::fem::tet_kernels

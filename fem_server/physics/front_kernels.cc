#include "fem_server/physics/front_kernels.h"

#include "fem_server/physics/cpu_features.h"

namespace femservo::fem::front {
namespace {

#ifdef FEMSERVO_AVX2_KERNELS
bool UseAvx2() { return CpuHasAvx2Fma(); }
#else
bool UseAvx2() { return false; }
#endif

}  // namespace

bool FactorFront(int nr, int nc, double* l, double* f22) {
#ifdef FEMSERVO_AVX2_KERNELS
  if (UseAvx2()) return avx2::FactorFront(nr, nc, l, f22);
#endif
  return generic::FactorFront(nr, nc, l, f22);
}

void ForwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, double* g) {
#ifdef FEMSERVO_AVX2_KERNELS
  if (UseAvx2()) return avx2::ForwardSupernode(nr, nc, l, xs, ldx, k, g);
#endif
  generic::ForwardSupernode(nr, nc, l, xs, ldx, k, g);
}

void BackwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, const double* g) {
#ifdef FEMSERVO_AVX2_KERNELS
  if (UseAvx2()) return avx2::BackwardSupernode(nr, nc, l, xs, ldx, k, g);
#endif
  generic::BackwardSupernode(nr, nc, l, xs, ldx, k, g);
}

const char* KernelName() { return UseAvx2() ? "avx2" : "generic"; }

}  // namespace femservo::fem::front

#include "fem_server/physics/front_kernels.h"

#include "fem_server/physics/cpu_features.h"

namespace femservo::fem::front {
namespace {

enum class Isa { kGeneric, kAvx2, kAvx512 };

Isa Pick() {
#ifdef FEMSERVO_AVX2_KERNELS
  static const Isa isa = CpuHasAvx512() ? Isa::kAvx512 : CpuHasAvx2Fma() ? Isa::kAvx2 : Isa::kGeneric;
  return isa;
#else
  return Isa::kGeneric;
#endif
}

}  // namespace

bool FactorFront(int nr, int nc, double* l, double* f22) {
#ifdef FEMSERVO_AVX2_KERNELS
  if (Pick() == Isa::kAvx512) return avx512::FactorFront(nr, nc, l, f22);
  if (Pick() == Isa::kAvx2) return avx2::FactorFront(nr, nc, l, f22);
#endif
  return generic::FactorFront(nr, nc, l, f22);
}

void ForwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, double* g) {
#ifdef FEMSERVO_AVX2_KERNELS
  if (Pick() == Isa::kAvx512) return avx512::ForwardSupernode(nr, nc, l, xs, ldx, k, g);
  if (Pick() == Isa::kAvx2) return avx2::ForwardSupernode(nr, nc, l, xs, ldx, k, g);
#endif
  generic::ForwardSupernode(nr, nc, l, xs, ldx, k, g);
}

void BackwardSupernode(int nr, int nc, const double* l, double* xs, int ldx, int k, const double* g) {
#ifdef FEMSERVO_AVX2_KERNELS
  if (Pick() == Isa::kAvx512) return avx512::BackwardSupernode(nr, nc, l, xs, ldx, k, g);
  if (Pick() == Isa::kAvx2) return avx2::BackwardSupernode(nr, nc, l, xs, ldx, k, g);
#endif
  generic::BackwardSupernode(nr, nc, l, xs, ldx, k, g);
}

const char* KernelName() {
  switch (Pick()) {
    case Isa::kAvx512: return "avx512";
    case Isa::kAvx2: return "avx2";
    case Isa::kGeneric: break;
  }
  return "generic";
}

}  // namespace femservo::fem::front

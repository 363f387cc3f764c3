#include "fem_server/physics/front_kernels.h"

#include <atomic>

#include "fem_server/physics/cpu_features.h"

namespace femservo::fem::front {
namespace {

enum class Isa { kGeneric, kAvx2, kAvx512 };

Isa Best() {
#ifdef FEMSERVO_AVX2_KERNELS
  return CpuHasAvx512() ? Isa::kAvx512 : CpuHasAvx2Fma() ? Isa::kAvx2 : Isa::kGeneric;
#else
  return Isa::kGeneric;
#endif
}

std::atomic<Isa>& Chosen() {
  static std::atomic<Isa> isa{Best()};
  return isa;
}

Isa Pick() { return Chosen().load(std::memory_order_relaxed); }

}  // namespace

bool UseKernels(const std::string& name) {
  Isa isa;
  if (name == "best") isa = Best();
  else if (name == "generic") isa = Isa::kGeneric;
  else if (name == "avx2" && Best() != Isa::kGeneric) isa = Isa::kAvx2;
  else if (name == "avx512" && Best() == Isa::kAvx512) isa = Isa::kAvx512;
  else return false;
  Chosen().store(isa);
  return true;
}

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

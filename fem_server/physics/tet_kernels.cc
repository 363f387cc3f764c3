#include "fem_server/physics/tet_kernels.h"

#include "fem_server/physics/cpu_features.h"

namespace femservo::fem::tet_kernels {

int EvaluateTets(const TetBatch& batch) {
#ifdef FEMSERVO_AVX2_KERNELS
  if (CpuHasAvx2Fma()) return avx2::EvaluateTets(batch);
#endif
  return generic::EvaluateTets(batch);
}

bool PolarNewton(const double* f, double* r) { return generic::PolarNewton(f, r); }

const char* KernelName() {
#ifdef FEMSERVO_AVX2_KERNELS
  if (CpuHasAvx2Fma()) return "avx2";
#endif
  return "generic";
}

}  // namespace femservo::fem::tet_kernels

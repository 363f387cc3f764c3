#include "fem_server/physics/cpu_features.h"

#include <strings.h>

#include <initializer_list>

// OpenBLAS's own query; weak, so that another BLAS links too (it is null then).
extern "C" char* openblas_get_corename(void) __attribute__((weak));

namespace femservo::fem {

bool CpuHasAvx2Fma() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return has;
#else
  return false;
#endif
}

bool CpuHasAvx512() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  static const bool has = [] {
    __builtin_cpu_init();
    return CpuHasAvx2Fma() && __builtin_cpu_supports("avx512f");
  }();
  return has;
#else
  return false;
#endif
}

const char* BlasCoreName() {
  if (openblas_get_corename == nullptr) return "";
  const char* name = openblas_get_corename();
  return name == nullptr ? "" : name;
}

bool BlasHasAvx512Kernels() {
  static const bool has = [] {
    const char* core = BlasCoreName();
    for (const char* avx512 : {"SkylakeX", "Cooperlake", "SapphireRapids"}) {
      if (strcasecmp(core, avx512) == 0) return true;
    }
    return false;
  }();
  return has;
}

}  // namespace femservo::fem

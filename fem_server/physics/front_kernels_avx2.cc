// front_kernels.h built with AVX2 + FMA (this file only: see CMakeLists.txt);
// called only on CPUs that have both.
#include <immintrin.h>

#include "fem_server/physics/front_kernels.h"

#define FEMSERVO_FRONT_AVX2 1
namespace femservo::fem::front::avx2 {
#include "fem_server/physics/front_kernels_impl.inc"
}  // namespace femservo::fem::front::avx2

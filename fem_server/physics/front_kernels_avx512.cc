// front_kernels.h with the Schur update in AVX-512 tiles (16 rows x 4 columns),
// the rest as in the AVX2 build (this file only: see CMakeLists.txt); called
// only on CPUs (and kernels) that have AVX-512F.
#include <immintrin.h>

#include "fem_server/physics/front_kernels.h"

#define FEMSERVO_FRONT_AVX2 1
#define FEMSERVO_FRONT_AVX512 1
namespace femservo::fem::front::avx512 {
#include "fem_server/physics/front_kernels_impl.inc"
}  // namespace femservo::fem::front::avx512

// tet_kernels.h built with AVX2 + FMA (this file only: see CMakeLists.txt);
// called only on CPUs that have both.
#include "fem_server/physics/tet_kernels.h"

namespace femservo::fem::tet_kernels::avx2 {
#include "fem_server/physics/tet_kernels_impl.inc"
}  // namespace femservo::fem::tet_kernels::avx2

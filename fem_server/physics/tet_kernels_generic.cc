// tet_kernels.h for any CPU: the baseline instruction set.
#include "fem_server/physics/tet_kernels.h"

namespace femservo::fem::tet_kernels::generic {
#include "fem_server/physics/tet_kernels_impl.inc"
}  // namespace femservo::fem::tet_kernels::generic

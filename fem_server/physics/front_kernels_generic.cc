// front_kernels.h for any x86-64 (or other) CPU: plain loops.
#include "fem_server/physics/front_kernels.h"

namespace femservo::fem::front::generic {
#include "fem_server/physics/front_kernels_impl.inc"
}  // namespace femservo::fem::front::generic

#include "procs/perception_lcm/library_threads.h"

// Weak: resolved when libopenblas is loaded, null otherwise.
extern "C" void openblas_set_num_threads(int num_threads) __attribute__((weak));
extern "C" int blas_thread_shutdown_(void) __attribute__((weak));

namespace femservo {

void StopLibraryThreads() {
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(1);
  if (blas_thread_shutdown_ != nullptr) blas_thread_shutdown_();
}

}  // namespace femservo

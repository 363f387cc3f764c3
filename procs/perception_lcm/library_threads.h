#pragma once
/// @file
/// Stops the worker threads that OpenBLAS (linked in through ViSP) starts
/// when it is loaded, before main(): they do not block SIGINT/SIGTERM, so
/// the kernel delivers a stop signal to them and the default action kills
/// the process instead of RunProcess stopping it cleanly (exit 143).

namespace femservo {

/// Sets OpenBLAS to one thread and joins its worker threads (when OpenBLAS
/// is loaded; otherwise does nothing). Call first thing in main(), before
/// RunProcess. BLAS then runs on the calling threads, as the 2-core budget
/// of a perception process wants anyway (PERF_NOTES: threads fight).
void StopLibraryThreads();

}  // namespace femservo

#pragma once
/// @file
/// Run-time CPU checks for the kernels built for one instruction set
/// (front_kernels_avx2.cc, tet_kernels_avx2.cc).

namespace femservo::fem {

/// Whether this CPU has AVX2 and FMA (checked once).
bool CpuHasAvx2Fma();

}  // namespace femservo::fem

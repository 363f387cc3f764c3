#pragma once
/// @file
/// Run-time CPU checks for the kernels built for one instruction set
/// (front_kernels_avx512.cc, front_kernels_avx2.cc,
/// tet_kernels_avx2.cc), and which kernels the
/// system BLAS runs.

namespace femservo::fem {

/// Whether this CPU has AVX2 and FMA (checked once).
bool CpuHasAvx2Fma();

/// Whether this CPU has AVX-512F (with AVX2 and FMA) and the kernel saves
/// the zmm registers (checked once).
bool CpuHasAvx512();

/// The core type OpenBLAS picked at load time ("Haswell", "SkylakeX", ...),
/// or "" when the BLAS linked is not OpenBLAS.
const char* BlasCoreName();

/// Whether the system BLAS runs AVX-512 dgemm kernels (OpenBLAS core
/// SkylakeX, Cooperlake or SapphireRapids). Not the same as the CPU having
/// AVX-512: OpenBLAS 0.3.21 runs its Haswell kernels on AMD Zen 4/5.
bool BlasHasAvx512Kernels();

}  // namespace femservo::fem

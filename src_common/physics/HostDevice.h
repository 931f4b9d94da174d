// Marks the physics functions that both backends call. On the host they are forced inline: the
// neighbour loop and its pair lambda must fold into the particle's function, so that the sums
// stay in registers (a called loop keeps them in memory, and the CPU pass ran 17% slower).
#pragma once

#if defined(__CUDACC__)
#define VRSPH_HD __host__ __device__ __forceinline__
#else
#define VRSPH_HD inline __attribute__((always_inline))
#endif

// Marks the physics functions that both backends call. Empty when compiled without CUDA.
#pragma once

#if defined(__CUDACC__)
#define VRSPH_HD __host__ __device__ __forceinline__
#else
#define VRSPH_HD inline
#endif

# The CUDA backend (docs/design.md): library vrsph_gpu, linked into vrsph_app when
# VRSPH_HAVE_CUDA. The interaction kernels are templates over Features; each kernel x viscosity
# pair gets its own generated .cu file (8 density-diffusion x shifting variants each) so that a
# parallel build compiles them side by side.
find_package(CUDAToolkit REQUIRED)

set(VRSPH_GPU_KERNELS Wendland Cubic)
set(VRSPH_GPU_VISCOS None Artificial Laminar)
set(VRSPH_GPU_VARIANT_SOURCES)
foreach(VRSPH_K ${VRSPH_GPU_KERNELS})
  foreach(VRSPH_V ${VRSPH_GPU_VISCOS})
    set(out ${CMAKE_CURRENT_BINARY_DIR}/GpuInteraction${VRSPH_K}${VRSPH_V}.cu)
    configure_file(GpuInteractionVariant.cu.in ${out} @ONLY)
    list(APPEND VRSPH_GPU_VARIANT_SOURCES ${out})
  endforeach()
endforeach()

add_library(vrsph_gpu STATIC
  DeviceArray.cu DeviceCopyBatch.cu DeviceEvent.cu GpuDevice.cu GpuCellSort.cu GpuInteraction.cu GpuOpenBoundary.cu GpuSubdomain.cu
  GpuSubdomainState.cu GpuVres.cu
  ${VRSPH_GPU_VARIANT_SOURCES})
target_link_libraries(vrsph_gpu PUBLIC vrsph_lib CUDA::cudart)
set_target_properties(vrsph_gpu PROPERTIES CUDA_STANDARD 17 CUDA_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)
string(REPLACE ";" "," VRSPH_GPU_ARCH_LIST "${CMAKE_CUDA_ARCHITECTURES}")
target_compile_definitions(vrsph_gpu PRIVATE VRSPH_CUDA_ARCHITECTURES="${VRSPH_GPU_ARCH_LIST}")

# Device code in double like the CPU. Without FMA contraction every +, -, *, / and sqrt rounds as
# on the CPU (which compiles for plain x86-64, no FMA), so the two backends differ only where a
# library function (pow) rounds differently: see docs/gpu.md and tests/test_gpu_backend.cpp.
option(VRSPH_CUDA_FMAD "Let nvcc contract a*b+c into FMA in device code (faster, results differ from the CPU by rounding)" OFF)
set(VRSPH_GPU_FLAGS -Xcompiler=-Wall,-Wextra)
if(NOT VRSPH_CUDA_FMAD)
  list(APPEND VRSPH_GPU_FLAGS --fmad=false)
else()
  target_compile_definitions(vrsph_gpu PUBLIC VRSPH_CUDA_FMAD=1)  # tests that expect exact equality relax
endif()
if(VRSPH_WERROR)
  list(APPEND VRSPH_GPU_FLAGS -Xcompiler=-Werror --Werror=all-warnings)
endif()
# Minimum resident blocks per SM asked of the interaction kernels (__launch_bounds__): more blocks
# cap the registers per thread and raise occupancy (docs/results/gpu-throughput.md).
set(VRSPH_CUDA_MIN_BLOCKS 3 CACHE STRING "Min blocks per SM for the interaction kernels")
target_compile_definitions(vrsph_gpu PRIVATE VRSPH_CUDA_MIN_BLOCKS=${VRSPH_CUDA_MIN_BLOCKS})
target_compile_options(vrsph_gpu PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:${VRSPH_GPU_FLAGS}>)

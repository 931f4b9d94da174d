# CPU throughput benchmark (docs/results/cpu-throughput.md): a plain timing main, no Google
# Benchmark, so that the particle-steps/s and pairs/s figures come out as one table.
add_executable(vrsph-bench vrsph_bench.cpp)
target_compile_options(vrsph-bench PRIVATE ${VRSPH_WARNINGS})
target_link_libraries(vrsph-bench PRIVATE vrsph_app CLI11::CLI11)

# GPU throughput benchmark (docs/results/gpu-throughput.md), only with the CUDA backend. The main
# is plain C++ (the project's warnings); the CUDA runtime calls live in GpuBenchTools.cu.
if(VRSPH_HAVE_CUDA)
  find_package(CUDAToolkit REQUIRED)
  add_executable(vrsph-bench-gpu vrsph_bench_gpu.cpp GpuBenchTools.cu)
  target_compile_options(vrsph-bench-gpu PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:${VRSPH_WARNINGS}>
    $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-Wall,-Wextra>
    $<$<AND:$<COMPILE_LANGUAGE:CUDA>,$<BOOL:${VRSPH_WERROR}>>:-Xcompiler=-Werror --Werror=all-warnings>)
  set_target_properties(vrsph-bench-gpu PROPERTIES CUDA_STANDARD 17 CUDA_STANDARD_REQUIRED ON)
  target_link_libraries(vrsph-bench-gpu PRIVATE vrsph_app CUDA::cudart CLI11::CLI11)
endif()

# The GPU's timeline of any program (bench/gpu-timeline/GpuTimeline.cpp): a CUPTI injection
# library, loaded through CUDA_INJECTION64_PATH. Plain C++ on CUPTI's C API.
if(VRSPH_HAVE_CUDA AND TARGET CUDA::cupti)
  add_library(vrsph-gpu-timeline SHARED gpu-timeline/GpuTimeline.cpp)
  target_compile_options(vrsph-gpu-timeline PRIVATE ${VRSPH_WARNINGS})
  target_link_libraries(vrsph-gpu-timeline PRIVATE CUDA::cupti nlohmann_json::nlohmann_json)
endif()

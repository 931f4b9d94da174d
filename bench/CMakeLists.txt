# CPU throughput benchmark (docs/results/cpu-throughput.md): a plain timing main, no Google
# Benchmark, so that the particle-steps/s and pairs/s figures come out as one table.
add_executable(vrsph-bench vrsph_bench.cpp)
target_compile_options(vrsph-bench PRIVATE ${VRSPH_WARNINGS})
target_link_libraries(vrsph-bench PRIVATE vrsph_app)

# vrsph-post: reads solver output files; never links the solver library.
# FFTW3 is optional for the solver build: without it (e.g. a machine with no pkg-config) vrsph-post
# and its tests are left out, with a message.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
endif()
if(NOT FFTW3_FOUND)
  message(STATUS "VRSPH: vrsph-post not built (FFTW3 not found through pkg-config)")
  return()
endif()

add_library(vrsph_post_lib STATIC
  CsvReader.cpp ForceComparison.cpp ForceOptions.cpp ForceReport.cpp ForceSeries.cpp ProbeSeries.cpp
  ProbeStats.cpp RunComparison.cpp Spectrum.cpp)
target_include_directories(vrsph_post_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(vrsph_post_lib PRIVATE ${VRSPH_WARNINGS})
target_link_libraries(vrsph_post_lib PUBLIC PkgConfig::FFTW3 CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(vrsph-post vrsph_post.cpp)
target_compile_options(vrsph-post PRIVATE ${VRSPH_WARNINGS})
target_link_libraries(vrsph-post PRIVATE vrsph_post_lib)

# The plot scripts sit next to vrsph-post in the build tree, so plot_forces.py finds it there.
foreach(script plot_forces.py plot_probes.py)
  configure_file(${script} ${CMAKE_CURRENT_BINARY_DIR}/${script} COPYONLY)
endforeach()

# vrsph-post: reads solver output files; never links the solver library.
# FFTW3 is optional for the solver build: without it (e.g. a machine with no pkg-config) vrsph-post
# and its test are left out, with a message.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
endif()
if(NOT FFTW3_FOUND)
  message(STATUS "VRSPH: vrsph-post not built (FFTW3 not found through pkg-config)")
  return()
endif()

add_library(vrsph_post_lib STATIC ForceSeries.cpp Spectrum.cpp)
target_include_directories(vrsph_post_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(vrsph_post_lib PRIVATE ${VRSPH_WARNINGS})
target_link_libraries(vrsph_post_lib PUBLIC PkgConfig::FFTW3)

add_executable(vrsph-post vrsph_post.cpp)
target_compile_options(vrsph-post PRIVATE ${VRSPH_WARNINGS})
target_link_libraries(vrsph-post PRIVATE vrsph_post_lib CLI11::CLI11 nlohmann_json::nlohmann_json)

find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/test_*.cpp is one executable; labels: "unit", "physics" or "long" by file name prefix.
file(GLOB VRSPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${VRSPH_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_post_|^test_physics_cylinder" AND NOT TARGET vrsph_post_lib)
    continue()  # the post-processing library was not built (no FFTW3)
  endif()
  add_executable(${name} ${src})
  # -O1 for the test programs' own code in optimised builds: their runs' time is spent in the
  # libraries (built as configured), and -O1 compiles the test files in a third to two thirds of
  # -O3's time. Floating point rounds the same at both levels (no fast-math; no FMA on x86-64's
  # baseline), so what a test computes itself does not change.
  target_compile_options(${name} PRIVATE ${VRSPH_WARNINGS} $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  if(name MATCHES "^test_post_")
    target_link_libraries(${name} PRIVATE vrsph_post_lib)  # vrsph-post stands apart from the solver
  else()
    target_link_libraries(${name} PRIVATE vrsph_app)
    target_compile_definitions(${name} PRIVATE VRSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               VRSPH_BINARY="$<TARGET_FILE:vrsph>")
    add_dependencies(${name} vrsph)
    if(name STREQUAL "test_physics_cylinder")
      target_link_libraries(${name} PRIVATE vrsph_post_lib)  # St from the same Welch PSD as vrsph-post
    endif()
  endif()
  # COST: a fresh clone has no timing history, so ctest -j would start the minute-long physics
  # runs last, in file order, one after another; a higher cost starts the longest (the reduced
  # cylinder, 4 to 8 minutes on one core) before the rest so that it does not end the run alone.
  if(name MATCHES "^test_long_")
    set(label long)  # minutes each: run by hand (ctest -L long), not by tools/run-tests.sh
    set(cost 1)
  elseif(name MATCHES "^test_physics_")
    set(label physics)
    if(name STREQUAL "test_physics_cylinder")
      set(cost 1000)
    else()
      set(cost 100)
    endif()
  else()
    set(label unit)
    set(cost 1)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} COST ${cost} DISCOVERY_TIMEOUT 60)
endforeach()

# The plot scripts, end to end on synthetic CSVs through vrsph-post (the copies next to it in the
# build tree). The script exits 77, reported as skipped, when matplotlib is missing.
if(TARGET vrsph-post)
  find_program(VRSPH_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(VRSPH_PYTHON3 python3)
  if(VRSPH_PYTHON3)
    add_test(NAME post_plot_scripts
             COMMAND ${VRSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/post_plot_scripts.py
                     --vrsph-post $<TARGET_FILE:vrsph-post> --work ${CMAKE_CURRENT_BINARY_DIR}/post_plot_scripts)
    set_tests_properties(post_plot_scripts PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
  else()
    message(STATUS "VRSPH: post_plot_scripts test left out (no python3)")
  endif()
endif()

# The stability stress suite's script end to end on its cheapest run (Taylor-Green from a jittered
# start, about 10 s): the case edits, the run, the verdict and the tables.
find_program(VRSPH_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(VRSPH_PYTHON3 python3)
if(VRSPH_PYTHON3)
  add_test(NAME stress_suite_smoke
           COMMAND ${VRSPH_PYTHON3} ${PROJECT_SOURCE_DIR}/bench/stress/run-stress.py --groups jitter
                   --only taylorgreen_jit0.1 --jobs 1 --vrsph $<TARGET_FILE:vrsph>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/stress_smoke)
  set_tests_properties(stress_suite_smoke PROPERTIES LABELS physics FIXTURES_SETUP stress_smoke)
  # --report on the same folder: the tables rebuilt from the run's stress.json without running it.
  add_test(NAME stress_suite_report
           COMMAND ${VRSPH_PYTHON3} ${PROJECT_SOURCE_DIR}/bench/stress/run-stress.py --report --groups jitter
                   --only taylorgreen_jit0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/stress_smoke)
  set_tests_properties(stress_suite_report PROPERTIES LABELS physics FIXTURES_REQUIRED stress_smoke)
endif()

# The accuracy-against-cost suite's script end to end on its smoke set (one resolution of each
# case and configuration, about 30 s): the case edits, the runs, the errors, the tables and plots.
if(VRSPH_PYTHON3)
  add_test(NAME accuracy_suite_smoke
           COMMAND ${VRSPH_PYTHON3} ${PROJECT_SOURCE_DIR}/bench/accuracy/run-accuracy.py --set smoke
                   --vrsph $<TARGET_FILE:vrsph> --out ${CMAKE_CURRENT_BINARY_DIR}/accuracy_smoke)
  set_tests_properties(accuracy_suite_smoke PROPERTIES LABELS physics)
  # The sphere's CI-sized version (examples/sphere3d/ci_check.py, about 15 s): the 3D inlet and
  # outlet, the mDBC sphere, its forces and the post-processor together.
  add_test(NAME sphere3d_ci
           COMMAND ${VRSPH_PYTHON3} ${PROJECT_SOURCE_DIR}/examples/sphere3d/ci_check.py --vrsph $<TARGET_FILE:vrsph>
                   --post $<TARGET_FILE:vrsph-post> --out ${CMAKE_CURRENT_BINARY_DIR}/sphere3d_ci)
  set_tests_properties(sphere3d_ci PROPERTIES LABELS physics)
endif()

cmake_minimum_required(VERSION 3.24)
project(VRSPH VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VRSPH_WERROR "Treat warnings as errors" OFF)
set(VRSPH_WITH_VTK AUTO CACHE STRING "Write VTK output through the VTK library (ON, OFF, AUTO)")
option(VRSPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VRSPH_BUILD_BENCH "Build the benchmarks" ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

set(VRSPH_HAVE_VTK OFF)
if(NOT VRSPH_WITH_VTK STREQUAL "OFF")
  if(VRSPH_WITH_VTK STREQUAL "ON")
    find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
  else()
    find_package(VTK QUIET COMPONENTS IOXML CommonCore CommonDataModel)
  endif()
  if(VTK_FOUND)
    set(VRSPH_HAVE_VTK ON)
  endif()
endif()
message(STATUS "VRSPH: VTK output ${VRSPH_HAVE_VTK}")

set(VRSPH_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(VRSPH_WERROR)
  list(APPEND VRSPH_WARNINGS -Werror)
endif()

# One library for the solver; layering (physics <- case <- core <- cpu/io/mr <- lts <- app) is kept
# by what each file includes, see DESIGN.md section 5.
file(GLOB VRSPH_SOURCES CONFIGURE_DEPENDS
  src_common/case/*.cpp src_common/core/*.cpp src_common/cpu/*.cpp src_common/io/*.cpp
  src_mr/*.cpp src_lts/*.cpp)
add_library(vrsph_lib STATIC ${VRSPH_SOURCES})
target_include_directories(vrsph_lib PUBLIC ${PROJECT_SOURCE_DIR}/src_common ${PROJECT_SOURCE_DIR})
target_compile_options(vrsph_lib PRIVATE ${VRSPH_WARNINGS})
target_compile_definitions(vrsph_lib PUBLIC VRSPH_VERSION="${PROJECT_VERSION}")
target_link_libraries(vrsph_lib PUBLIC OpenMP::OpenMP_CXX tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
if(VRSPH_HAVE_VTK)
  target_compile_definitions(vrsph_lib PUBLIC VRSPH_HAVE_VTK=1)
  target_link_libraries(vrsph_lib PRIVATE ${VTK_LIBRARIES})
endif()

# The application layer (run loop, checkpoints, summary) as a library, so tests drive it too.
file(GLOB VRSPH_APP_SOURCES CONFIGURE_DEPENDS src_common/app/*.cpp)
list(REMOVE_ITEM VRSPH_APP_SOURCES ${PROJECT_SOURCE_DIR}/src_common/app/main.cpp)
add_library(vrsph_app STATIC ${VRSPH_APP_SOURCES})
target_compile_options(vrsph_app PRIVATE ${VRSPH_WARNINGS})
target_link_libraries(vrsph_app PUBLIC vrsph_lib)

add_executable(vrsph src_common/app/main.cpp)
target_compile_options(vrsph PRIVATE ${VRSPH_WARNINGS})
target_link_libraries(vrsph PRIVATE vrsph_app CLI11::CLI11)

if(VRSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VRSPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

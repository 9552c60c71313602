cmake_minimum_required(VERSION 3.22)
project(swarmsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SWARMSIM_WERROR "treat warnings as errors" ON)
option(SWARMSIM_BUILD_TESTS "build the test suite" ON)
option(SWARMSIM_BUILD_BENCHMARKS "build the benchmarks" ON)
option(SWARMSIM_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# the Python module (core/python/). Off under the sanitizers by default: an instrumented
# extension only loads into Debian's uninstrumented python3 with libasan preloaded, and then
# reports the interpreter's own allocations, not ours
if(SWARMSIM_SANITIZE)
  set(SWARMSIM_PYTHON_DEFAULT OFF)
else()
  set(SWARMSIM_PYTHON_DEFAULT ON)
endif()
option(SWARMSIM_BUILD_PYTHON "build the Python module swarmsim (pybind11)" ${SWARMSIM_PYTHON_DEFAULT})
# the vector code (core/simd/simd.h): native (SSE2, and AVX-512 kernels picked at run time) or
# scalar (plain loops everywhere, the build CI tests so that every fallback compiles and agrees)
set(SWARMSIM_SIMD native CACHE STRING "vector code: native or scalar")
set_property(CACHE SWARMSIM_SIMD PROPERTY STRINGS native scalar)
if(NOT SWARMSIM_SIMD MATCHES "^(native|scalar)$")
  message(FATAL_ERROR "SWARMSIM_SIMD must be native or scalar, not '${SWARMSIM_SIMD}'")
endif()

# everything lands in the build folder root: build/swarmsim, build/plugins/*.so
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(SWARMSIM_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)

add_library(swarmsim_warnings INTERFACE)
target_compile_options(swarmsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${SWARMSIM_WERROR}>:-Werror>)

# floating point is IEEE operation by operation: no fusing into multiply-adds, so a run gives
# the same bits whatever instruction set the compiler targets
add_compile_options(-ffp-contract=off)
if(SWARMSIM_SIMD STREQUAL "scalar")
  add_compile_definitions(SWARMSIM_SIMD_SCALAR)
endif()

if(SWARMSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(SDL2 REQUIRED CONFIG)
find_package(SDL2_image CONFIG QUIET)
if(NOT TARGET SDL2_image::SDL2_image)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SDL2_IMAGE REQUIRED IMPORTED_TARGET SDL2_image)
  add_library(SDL2_image::SDL2_image ALIAS PkgConfig::SDL2_IMAGE)
endif()
# images are read and written with libpng directly: its messages are caught, never printed
find_package(PNG REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options log log_setup)
find_package(Threads REQUIRED)

include(cmake/SwarmsimPlugin.cmake)
add_subdirectory(core)
add_subdirectory(plugins)
if(SWARMSIM_BUILD_PYTHON)
  add_subdirectory(core/python)
endif()

if(SWARMSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(SWARMSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tools/bench)
endif()

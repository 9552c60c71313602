# benchmarks (not tests): micro-benchmarks with Google Benchmark and the whole-run benchmark
file(GLOB SWARMSIM_MICRO_BENCH CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_microbench.cpp)
if(SWARMSIM_MICRO_BENCH)
  add_executable(swarmsim_microbench ${SWARMSIM_MICRO_BENCH})
  target_link_libraries(swarmsim_microbench PRIVATE swarmsim_core_internal benchmark::benchmark_main)
  # the random worlds of the caster tests (tests/core/sense/ray_scene_util.h)
  target_include_directories(swarmsim_microbench PRIVATE ${PROJECT_SOURCE_DIR}/tests/core/sense)
  # benchmarks read the arena images from data/ and the configurations from config/; the
  # run-state ones load the build's plugins from beside the binary
  target_compile_definitions(swarmsim_microbench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(swarmsim_microbench PROPERTIES BUILD_RPATH "$ORIGIN")
endif()

# the whole-run benchmark: build/swarmsim_bench (robot-steps per second)
add_executable(swarmsim_bench ${CMAKE_CURRENT_SOURCE_DIR}/run_bench.cpp)
target_link_libraries(swarmsim_bench PRIVATE swarmsim_core_internal swarmsim_warnings)
target_compile_definitions(swarmsim_bench PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(swarmsim_bench PROPERTIES BUILD_RPATH "$ORIGIN")

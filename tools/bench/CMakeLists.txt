# benchmarks (not tests): micro-benchmarks with Google Benchmark and the whole-run benchmark
file(GLOB SWARMSIM_MICRO_BENCH CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_microbench.cpp)
if(SWARMSIM_MICRO_BENCH)
  add_executable(swarmsim_microbench ${SWARMSIM_MICRO_BENCH})
  target_link_libraries(swarmsim_microbench PRIVATE swarmsim_core_internal benchmark::benchmark_main)
endif()

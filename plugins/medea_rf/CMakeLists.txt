# mEDEA_rf: the logic as a static library (for the unit tests and benchmarks) + the plugin
file(GLOB MEDEA_RF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM MEDEA_RF_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plugin.cpp)

add_library(medea_rf_core STATIC ${MEDEA_RF_SOURCES})
set_target_properties(medea_rf_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(medea_rf_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(medea_rf_core PUBLIC swarmsim::core PRIVATE swarmsim_simd swarmsim_warnings)
# no fused multiply-add: the AVX2 and baseline network kernels must give the same bits
target_compile_options(medea_rf_core PRIVATE -ffp-contract=off -Wno-psabi)
# rf's square roots eight at a time: a root of a negative number (which rf never takes) need
# not set errno, so the compiler may use one vector square root (the same correctly rounded
# bits as the scalar one)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/relative_fitness.cpp PROPERTIES
                            COMPILE_OPTIONS -fno-math-errno)

swarmsim_add_plugin(medea_rf plugin.cpp)
target_link_libraries(medea_rf PRIVATE medea_rf_core)

# the micro-benchmark target (tools/bench, configured after this folder) needs the logic too
function(medea_rf_link_microbench)
  if(TARGET swarmsim_microbench)
    target_link_libraries(swarmsim_microbench PRIVATE medea_rf_core)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL medea_rf_link_microbench)

# unit tests of the mEDEA_rf logic, and integration runs of the real binary
file(GLOB MEDEA_RF_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(medea_rf_tests ${MEDEA_RF_TESTS})
target_link_libraries(medea_rf_tests PRIVATE medea_rf_core swarmsim_warnings GTest::gtest_main)
target_compile_definitions(medea_rf_tests PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(medea_rf_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)

# each variant: a seeded 20,000-iteration run twice (the second with 2 threads for il and
# evo_il), identical and sane (needs `cmake --build <dir> --target swarmsim medea_rf`)
foreach(variant baseline il evo evo_il)
  if(variant MATCHES "il")
    set(threads 2)
  else()
    set(threads 1)
  endif()
  add_test(NAME medea_rf_integration_${variant}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_variant.py
      --binary $<TARGET_FILE:swarmsim>
      --properties ${PROJECT_SOURCE_DIR}/config/gecco2017/balanced-s5000-${variant}.properties
      --work ${CMAKE_CURRENT_BINARY_DIR}/integration_${variant} --threads ${threads})
  set_tests_properties(medea_rf_integration_${variant} PROPERTIES TIMEOUT 120
    LABELS "integration;medea_rf")
endforeach()

# the 36 GECCO 2017 files pass the binary's own validation
add_test(NAME medea_rf_gecco2017_configs_validate
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validate_configs.py
    --binary $<TARGET_FILE:swarmsim> --configs ${PROJECT_SOURCE_DIR}/config/gecco2017)
set_tests_properties(medea_rf_gecco2017_configs_validate PROPERTIES TIMEOUT 120
  LABELS "integration;medea_rf")
# (plugin_test_support.h: the scratch output and the still world the plugins' tests share)
target_include_directories(medea_rf_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugins)

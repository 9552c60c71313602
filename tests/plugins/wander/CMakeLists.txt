# the wander plugin compiled into its test, driven only through its descriptor (the public API)
add_executable(wander_tests wander_test.cpp ${PROJECT_SOURCE_DIR}/plugins/wander/wander.cpp
  ${PROJECT_SOURCE_DIR}/plugins/wander/wander_fast.cpp)
target_link_libraries(wander_tests PRIVATE swarmsim_core swarmsim_simd swarmsim_warnings
  GTest::gtest_main)
gtest_discover_tests(wander_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
# (plugin_test_support.h: the scratch output and the still world the plugins' tests share)
target_include_directories(wander_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugins)

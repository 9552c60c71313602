# the forage plugin as the engine loads it (dlopen of the built forage.so): its controller's
# rule, its checks, and whole runs through runExperiment
add_executable(forage_tests forage_test.cpp)
target_link_libraries(forage_tests PRIVATE swarmsim_core_internal swarmsim_warnings
  GTest::gtest_main)
target_compile_definitions(forage_tests PRIVATE SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SWARMSIM_PLUGIN_DIR="${SWARMSIM_PLUGIN_OUTPUT_DIR}")
add_dependencies(forage_tests forage)
gtest_discover_tests(forage_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SDL_VIDEODRIVER=dummy")
# (plugin_test_support.h: the scratch output and the still world the plugins' tests share)
target_include_directories(forage_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugins)

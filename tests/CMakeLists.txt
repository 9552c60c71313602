# unit tests mirror the sources: tests/core/<module>/*_test.cpp, tests/plugins/<name>/*_test.cpp
file(GLOB_RECURSE SWARMSIM_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(core_tests ${SWARMSIM_CORE_TESTS})
target_link_libraries(core_tests PRIVATE swarmsim_core_internal swarmsim_warnings GTest::gtest_main
  SDL2::SDL2 SDL2_image::SDL2_image)
target_compile_definitions(core_tests PRIVATE
  SWARMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SWARMSIM_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SWARMSIM_PLUGIN_DIR="${SWARMSIM_PLUGIN_OUTPUT_DIR}")
gtest_discover_tests(core_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SDL_VIDEODRIVER=dummy")

file(GLOB plugin_test_dirs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/plugins ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*)
foreach(name ${plugin_test_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${name} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${name}/CMakeLists.txt)
    add_subdirectory(plugins/${name})
  endif()
endforeach()

add_subdirectory(scenarios)

# the engine tests load the real wander plugin from the build's plugin folder
if(TARGET wander)
  add_dependencies(core_tests wander)
endif()

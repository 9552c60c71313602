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
# and a plugin registered as built against plugin API 2, beside the tests (not on the path)
add_library(old_api_plugin MODULE ${CMAKE_CURRENT_SOURCE_DIR}/core/plugin/old_api_plugin.cpp)
target_link_libraries(old_api_plugin PRIVATE swarmsim_core swarmsim_warnings)
set_target_properties(old_api_plugin PROPERTIES PREFIX "" OUTPUT_NAME old_api
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(core_tests old_api_plugin)
target_compile_definitions(core_tests PRIVATE
  SWARMSIM_OLD_API_PLUGIN="${CMAKE_CURRENT_BINARY_DIR}/old_api.so")

# the Python tools (campaign, analysis, calibration): one CTest test per test file, against
# this build's binary
file(GLOB SWARMSIM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*_test.py)
foreach(file ${SWARMSIM_PYTHON_TESTS})
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME python.${stem}
    COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/tools -p ${stem}.py -v
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # (SWARMSIM_NO_BUILD: the tools under test take the build as it is, tools/build)
  set_tests_properties(python.${stem} PROPERTIES LABELS "python;release-only" TIMEOUT 900
    ENVIRONMENT "SWARMSIM_BINARY=$<TARGET_FILE:swarmsim>;SDL_VIDEODRIVER=dummy;SWARMSIM_NO_BUILD=1")
endforeach()

# the out-of-tree plugin project: install into a temporary prefix, build prj/template, run it
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/template_project/run.sh)
  add_test(NAME scenario.template_project
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/template_project/run.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(scenario.template_project PROPERTIES LABELS "scenario;release-only" TIMEOUT 600
    ENVIRONMENT "SDL_VIDEODRIVER=dummy")
endif()

# a real single-node Slurm (slurmctld + slurmd on 127.0.0.1) runs a tiny campaign; exit 77 when
# it cannot start here (not root, packages not installable), which CTest reports as skipped
add_test(NAME slurm.campaign COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/run_slurm_test.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.campaign PROPERTIES LABELS "slurm;release-only" TIMEOUT 900
  SKIP_RETURN_CODE 77 ENVIRONMENT "SWARMSIM_BINARY=$<TARGET_FILE:swarmsim>;SDL_VIDEODRIVER=dummy")

# the same bits with and without AVX-512: each case natively and under valgrind (whose
# processor has none), state hashes compared
add_test(NAME determinism.instruction_sets
  COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/determinism
    -p instruction_sets_test.py -v
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(determinism.instruction_sets PROPERTIES LABELS "release-only" TIMEOUT 900
  ENVIRONMENT "SWARMSIM_BINARY=$<TARGET_FILE:swarmsim>;SDL_VIDEODRIVER=dummy")

# the layout rules: no include cycle between core/'s folders, no raw vector code outside
# core/simd, core/sense and core/spatial (tools/check_layout.py)
add_test(NAME layout.check COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check_layout.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(layout.check PROPERTIES LABELS "layout" TIMEOUT 60)

# the state hashes of fixed runs (wander, the four mEDEA_rf variants, every reading key), pinned
add_test(NAME determinism.pinned_hashes
  COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/determinism
    -p pinned_hashes_test.py -v
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# (in the scalar build too, whose every vector path is a plain loop: the same hashes)
if(SWARMSIM_SIMD STREQUAL "scalar")
  set(SWARMSIM_PINNED_LABELS "scalar")
else()
  set(SWARMSIM_PINNED_LABELS "release-only")
endif()
set_tests_properties(determinism.pinned_hashes PROPERTIES LABELS "${SWARMSIM_PINNED_LABELS}" TIMEOUT 600
  ENVIRONMENT "SWARMSIM_BINARY=$<TARGET_FILE:swarmsim>;SDL_VIDEODRIVER=dummy")

# the Python module (core/python/): pytest, one CTest test per file of tests/python/, against
# this build's module and binary (built and tested wherever the module is built: not under the
# sanitizers, see SWARMSIM_BUILD_PYTHON)
if(SWARMSIM_BUILD_PYTHON)
  file(GLOB SWARMSIM_MODULE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/*_test.py)
  foreach(file ${SWARMSIM_MODULE_TESTS})
    get_filename_component(stem ${file} NAME_WE)
    add_test(NAME pymodule.${stem}
      COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${file}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(pymodule.${stem} PROPERTIES LABELS "pymodule" TIMEOUT 600
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python;SWARMSIM_BINARY=$<TARGET_FILE:swarmsim>;SDL_VIDEODRIVER=dummy")
  endforeach()
endif()

# 10,000 robots (the large swarm's paths): the same state at 1 and 2 threads, pinned
add_test(NAME determinism.large_swarm
  COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/determinism
    -p large_swarm_test.py -v
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(determinism.large_swarm PROPERTIES LABELS "${SWARMSIM_PINNED_LABELS}" TIMEOUT 600
  ENVIRONMENT "SWARMSIM_BINARY=$<TARGET_FILE:swarmsim>;SDL_VIDEODRIVER=dummy")

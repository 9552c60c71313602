# scenario tests: each folder under tests/scenarios holding a scenario.json is one CTest test,
# scenario.<folder>, that runs the swarmsim binary on the folder's small .properties files in a
# fresh temporary working folder and checks exit code, messages and the files left behind
# (see run_scenario.py for the scenario.json format). Folders without one (common/) only hold
# files the scenarios import.
#
#   ctest --test-dir build -R scenario -j2
#   /usr/bin/python3 tests/scenarios/run_scenario.py good_tiny_run --binary build/swarmsim --keep
set(SWARMSIM_SCENARIO_PYTHON /usr/bin/python3 CACHE FILEPATH "the Python that runs the scenario tests")

file(GLOB scenario_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/*/scenario.json)
list(SORT scenario_files)
foreach(file ${scenario_files})
  get_filename_component(name ${file} DIRECTORY)
  add_test(NAME scenario.${name}
    COMMAND ${SWARMSIM_SCENARIO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario.py ${name}
            --binary $<TARGET_FILE:swarmsim>)
  # the scenarios run the wander plugin: without it built they are not run rather than failing
  set_tests_properties(scenario.${name} PROPERTIES
    ENVIRONMENT "SDL_VIDEODRIVER=dummy"
    REQUIRED_FILES "$<TARGET_FILE:swarmsim>;$<TARGET_FILE:wander>"
    LABELS scenario
    TIMEOUT 120)
endforeach()

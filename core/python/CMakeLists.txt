# the Python module: build/python/swarmsim/ (the package, its _swarmsim extension beside it),
# for Debian's /usr/bin/python3; `cmake --install` puts it in <prefix>/lib/python3/dist-packages
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the interpreter the module is built for")
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

set(SWARMSIM_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/swarmsim)
pybind11_add_module(swarmsim_python MODULE NO_EXTRAS
  module.cpp py_simulation.cpp py_world.cpp py_callbacks.cpp py_views.cpp)
target_link_libraries(swarmsim_python PRIVATE swarmsim_core swarmsim_core_internal swarmsim_warnings
  ${CMAKE_DL_LIBS})
target_compile_definitions(swarmsim_python PRIVATE SWARMSIM_VERSION="${PROJECT_VERSION}")
# (the build's module finds build/libswarmsim.so, the installed one <prefix>/lib/libswarmsim.so)
set_target_properties(swarmsim_python PROPERTIES
  OUTPUT_NAME _swarmsim
  LIBRARY_OUTPUT_DIRECTORY ${SWARMSIM_PYTHON_PACKAGE_DIR}
  BUILD_RPATH "$ORIGIN/../.."
  INSTALL_RPATH "$ORIGIN/../../..")
# the plugins are found beside libswarmsim.so: build them with the module
add_dependencies(swarmsim_python wander medea_rf forage)

# the pure-Python part of the package, copied next to the extension at every build
file(GLOB SWARMSIM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarmsim/*.py)
foreach(source ${SWARMSIM_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${SWARMSIM_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${SWARMSIM_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${source})
  list(APPEND SWARMSIM_PYTHON_COPIES ${SWARMSIM_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(swarmsim_python_sources ALL DEPENDS ${SWARMSIM_PYTHON_COPIES})
add_dependencies(swarmsim_python swarmsim_python_sources)

install(TARGETS swarmsim_python LIBRARY DESTINATION lib/python3/dist-packages/swarmsim)
install(FILES ${SWARMSIM_PYTHON_SOURCES} DESTINATION lib/python3/dist-packages/swarmsim)

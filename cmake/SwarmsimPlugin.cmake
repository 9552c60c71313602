# swarmsim_add_plugin(NAME SOURCES...): a controller plugin as a dlopen-able MODULE in build/plugins/
function(swarmsim_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE swarmsim::core)
  if(TARGET swarmsim_warnings)
    target_link_libraries(${name} PRIVATE swarmsim_warnings)
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${SWARMSIM_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden)
  # installed (when built) where the engine looks beside an installed binary:
  # <prefix>/lib/swarmsim/plugins
  install(TARGETS ${name} LIBRARY DESTINATION lib/swarmsim/plugins OPTIONAL)
endfunction()

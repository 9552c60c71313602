# the engine library every plugin and the binary link against
file(GLOB SWARMSIM_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/config/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simd/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/spatial/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/arena/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sense/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.cpp)

# the commit this build is made from (run.json, --version, the log), written at every build
# and only rewritten when it changes
set(SWARMSIM_GIT_COMMIT_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(swarmsim_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SWARMSIM_GIT_COMMIT_SOURCE}
    -P ${PROJECT_SOURCE_DIR}/cmake/WriteGitCommit.cmake
  BYPRODUCTS ${SWARMSIM_GIT_COMMIT_SOURCE}
  COMMENT "the git commit of this build")

add_library(swarmsim_core SHARED ${SWARMSIM_CORE_SOURCES} ${SWARMSIM_GIT_COMMIT_SOURCE})
add_dependencies(swarmsim_core swarmsim_git_commit)
add_library(swarmsim::core ALIAS swarmsim_core)
target_include_directories(swarmsim_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(swarmsim_core PRIVATE
  SWARMSIM_VERSION="${PROJECT_VERSION}"
  SWARMSIM_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/lib/swarmsim/plugins")
target_link_libraries(swarmsim_core
  PUBLIC Threads::Threads
  PRIVATE swarmsim_warnings SDL2::SDL2 SDL2_image::SDL2_image PNG::PNG Boost::log Boost::log_setup ${CMAKE_DL_LIBS})
# boost.log is linked dynamically
target_compile_definitions(swarmsim_core PRIVATE BOOST_LOG_DYN_LINK)
set_target_properties(swarmsim_core PROPERTIES OUTPUT_NAME swarmsim)

# internal headers for the tests and tools (not part of the plugin API)
add_library(swarmsim_core_internal INTERFACE)
target_include_directories(swarmsim_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmsim_core_internal INTERFACE swarmsim_core)

# the SIMD layer alone (core/simd/, header-only but for avx512Supported()), for the in-tree
# plugins' vector code: they include "simd/float4.h" or "simd/vector.h" and nothing else of core/
add_library(swarmsim_simd INTERFACE)
target_include_directories(swarmsim_simd INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(swarmsim ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
target_link_libraries(swarmsim PRIVATE swarmsim_core swarmsim_core_internal swarmsim_warnings
  Boost::program_options)
target_compile_definitions(swarmsim PRIVATE SWARMSIM_VERSION="${PROJECT_VERSION}")
# the installed binary finds libswarmsim.so in <prefix>/lib
set_target_properties(swarmsim PROPERTIES BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN/../lib")

install(TARGETS swarmsim swarmsim_core EXPORT swarmsimTargets
  RUNTIME DESTINATION bin LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
install(EXPORT swarmsimTargets NAMESPACE swarmsim:: DESTINATION lib/cmake/swarmsim)
install(FILES ${PROJECT_SOURCE_DIR}/cmake/SwarmsimPlugin.cmake ${PROJECT_SOURCE_DIR}/cmake/swarmsimConfig.cmake
  DESTINATION lib/cmake/swarmsim)

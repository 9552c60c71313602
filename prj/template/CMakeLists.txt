# an out-of-tree swarmsim plugin project: copy this folder, rename the plugin, build it against
# an installed (or built) swarmsim, and point SWARMSIM_PLUGIN_PATH at build/plugins
cmake_minimum_required(VERSION 3.22)
project(swarmsim_template LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# swarmsim::core and swarmsim_add_plugin(); the plugin lands in build/plugins/seeker.so
find_package(swarmsim REQUIRED)
swarmsim_add_plugin(seeker seeker.cpp)
target_compile_options(seeker PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)

cmake_minimum_required(VERSION 3.25)
project(walkmate VERSION 0.1.0 DESCRIPTION "Shared-control navigation for a pushed walking-companion robot" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WALKMATE_BUILD_TESTS "Build the gtest suite" ON)
option(WALKMATE_BUILD_BENCHMARKS "Build walkmate-bench and the Google Benchmark micro benchmarks" ON)
option(WALKMATE_WERROR "Treat warnings in walkmate's own code as errors" ON)
set(WALKMATE_SANITIZE "" CACHE STRING "Sanitizers for the whole build: '', 'address,undefined' or 'thread'")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(WalkmateDependencies)   # Eigen, OctoMap, FCL, libccd, NLopt, OMPL (wrapped), yaml-cpp
include(WalkmateModules)        # walkmate_add_module(), walkmate_add_test()
include(WalkmateFuzz)           # WALKMATE_FUZZ: libFuzzer harnesses in fuzz/ (clang)

# Compile options for walkmate's own targets only; dependency headers come in as SYSTEM.
add_library(walkmate_warnings INTERFACE)
target_compile_options(walkmate_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(WALKMATE_WERROR)
  target_compile_options(walkmate_warnings INTERFACE -Werror)
endif()
if(WALKMATE_SANITIZE)
  add_compile_options(-fsanitize=${WALKMATE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${WALKMATE_SANITIZE})
endif()

# ---------------------------------------------------------------------------------------------
# The library: one object library per responsibility (src/<module>), linked into one shared
# library walkmate::walkmate. Modules list the modules they use, so a module's tests build and
# link without the modules above it.
# ---------------------------------------------------------------------------------------------
add_subdirectory(src)

if(WALKMATE_BUILD_TESTS)
  enable_testing()
endif()
if(WALKMATE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(WALKMATE_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# The robot side: the ROS-free naoqi_driver adapter, and the ROS 1 node when ROS 1 is found.
add_subdirectory(ros)
if(WALKMATE_BUILD_TESTS)
  add_subdirectory(examples)
endif()

include(WalkmateInstall)
include(WalkmateDocs)          # the `docs` target: Doxygen API reference, warnings as errors

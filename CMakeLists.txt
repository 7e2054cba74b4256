# seaflood: flooding and seakeeping of damaged ships (after Gao 2012).
# One library per folder; dependencies run one way: coupling -> {ns, seakeeping} -> core.
cmake_minimum_required(VERSION 3.25)
project(seaflood VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEAFLOOD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEAFLOOD_BENCH "Build the benchmarks in bench/" ON)
option(SEAFLOOD_TESTS "Build the tests in tests/" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict warnings inside libstdc++ for ordinary std::string
# concatenation at -O2 and above (GCC bug 105329); nothing in our code triggers them.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(SEAFLOOD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(TOML11 REQUIRED)
# Open MPI spreads the frequencies of a `seaflood rao` sweep over ranks and machines
# (tools/mpi_ranks.hpp); without it the sweep runs in threads on one machine.
find_package(MPI COMPONENTS CXX)

# Sources are globbed per library folder so that adding a file needs no CMake edit;
# one concept per file is the rule, and the glob keeps the folder the single source of truth.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(seakeeping)
add_subdirectory(ns)
add_subdirectory(coupling)
add_subdirectory(tools)

if(SEAFLOOD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEAFLOOD_BENCH)
  add_subdirectory(bench)
endif()

cmake_minimum_required(VERSION 3.25)
project(asymov VERSION 0.1.0 DESCRIPTION "Hybrid task and motion planner (aSyMov)" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ASYMOV_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(ASYMOV_BUILD_TESTS "Build the test suite" ON)
option(ASYMOV_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra)
# GCC 12 reports -Wrestrict false positives inside std::string's operator+ at -O2
# (GCC bug 105329, fixed in 13); everything else of -Wall -Wextra stays on.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(ASYMOV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)

# Where the bundled data lives, for tests and benchmarks.
set(ASYMOV_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(src)

if(ASYMOV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(ASYMOV_BUILD_BENCH)
  add_subdirectory(bench)
endif()

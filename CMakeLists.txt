cmake_minimum_required(VERSION 3.18)
project(heatcover VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEATCOVER_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HEATCOVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEATCOVER_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# The commit `heatcover --version` names; empty: git describe of the source tree at build time.
set(HEATCOVER_COMMIT "" CACHE STRING "commit to report instead of git describe (for builds outside git)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(HEATCOVER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(GDAL CONFIG QUIET)
if(NOT GDAL_FOUND)
  find_package(GDAL REQUIRED)
endif()
find_package(PROJ REQUIRED CONFIG)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml dnn)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)  # packaging/: completion from --help

# Source paths that reach the binary (__FILE__ in OpenCV's assertion macros, debug info) are
# relative to the source tree, so no build path ends up in an installed binary (tests/packaging).
add_compile_options(-ffile-prefix-map=${CMAKE_SOURCE_DIR}/=)

# Warnings apply to our code only; third-party headers come in as SYSTEM.
set(HEATCOVER_WARNINGS -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND HEATCOVER_WARNINGS -Wshadow=local)
endif()

if(HEATCOVER_FUZZ)
  # Instrument every library for coverage-guided fuzzing (libFuzzer needs clang). This must
  # come before the libraries are added: add_compile_options only affects later targets.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(geo)
add_subdirectory(classify)
add_subdirectory(plan)
add_subdirectory(export)
add_subdirectory(pipeline)
# `make install` and CPack (scripts/package) install what is built and build nothing: the
# package test packs the tree the suite runs on.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
add_subdirectory(packaging)

if(HEATCOVER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(HEATCOVER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

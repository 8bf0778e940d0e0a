cmake_minimum_required(VERSION 3.25)
project(odolab VERSION 0.1.0 LANGUAGES CXX)

# odolab: a 2D TurtleBot3 simulator with a LiDAR mapper and a wheel-calibration harness.
# Every dependency is a Debian 12 package installed by tools/setup.sh; nothing is downloaded here.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere, so a Python module (a shared object) can link the
# libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ODOLAB_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(ODOLAB_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ODOLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ODOLAB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ODOLAB_FUZZ "Build the libFuzzer targets (clang; tests/fuzz)" OFF)
# The fuzz targets (tests/fuzz/<target>_fuzzer.cc): the lab layer's inputs, and the CLI's own.
set(ODOLAB_FUZZ_LAB_TARGETS world robot scenario drive_script carmen map_server set)
set(ODOLAB_FUZZ_CLI_TARGETS cli_flags sweep_parts replay json_writers)
option(ODOLAB_PORTABLE "Build without any x86 intrinsic (the same maps, bit for bit)" OFF)
option(ODOLAB_PYTHON "Build the Python module (pybind11, numpy: build/python/)" ON)
option(ODOLAB_ROS "Build the ROS 1 parts (bags) when Debian's ROS 1 packages are installed" ON)
# The Python the module is for: Debian's, never a pyenv or virtualenv one found first on PATH.
if(ODOLAB_PYTHON AND NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

# -ffp-contract=off keeps float results identical across optimisation levels (as Box2D does):
# no fused multiply-add unless we write one.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(ODOLAB_PORTABLE)
  add_compile_definitions(ODOLAB_PORTABLE)
endif()
if(ODOLAB_WERROR)
  add_compile_options(-Werror)
endif()
if(ODOLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ODOLAB_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ODOLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(box2d 2.4 REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(ZLIB REQUIRED)  # zlib1g-dev: gzipped logs (.log.gz, as the data sets are published)

# Debian splits OpenCV into per-module -dev packages that ship no CMake config (only the
# libopencv-dev meta package does), so the four modules we use are found by hand.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs videoio)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  add_library(opencv::${module} UNKNOWN IMPORTED)
  set_target_properties(opencv::${module} PROPERTIES
    IMPORTED_LOCATION "${OPENCV_${module}_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OPENCV_INCLUDE_DIR}")
endforeach()

# OSMesa (libosmesa6-dev): Mesa's off-screen software OpenGL, for the 3D view. The library
# exports the OpenGL entry points itself.
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
add_library(osmesa::osmesa UNKNOWN IMPORTED)
set_target_properties(osmesa::osmesa PROPERTIES
  IMPORTED_LOCATION "${OSMESA_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${OSMESA_INCLUDE_DIR}")

# Named worlds and robots ("turtlebot3_world", "waffle_pi") resolve against this folder unless
# ODOLAB_WORLDS is set in the environment.
set(ODOLAB_WORLDS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/worlds")

include_directories(${CMAKE_CURRENT_SOURCE_DIR})

# The layers, each on the ones before it: base (the shared vocabulary) <- sim (truth) and
# mapper (estimates), which never include each other <- tools (runs, pictures, the CLI).
add_subdirectory(mapper/base)
add_subdirectory(sim)
add_subdirectory(mapper)
if(ODOLAB_ROS)
  include(tools/cmake/ros1.cmake)
endif()
if(ODOLAB_HAVE_ROS)
  add_subdirectory(tools/ros)
endif()
add_subdirectory(tools)
if(ODOLAB_PYTHON)
  add_subdirectory(tools/python)
endif()

# `cmake --install build [--prefix P]`: the program, the shipped worlds and the Python module.
include(GNUInstallDirs)
install(TARGETS odolab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS odolab_app LIBRARY DESTINATION ${CMAKE_INSTALL_BINDIR})  # the launcher's module
install(DIRECTORY worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/odolab/worlds)

if(ODOLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(ODOLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# femservo: FEM-based deformation servoing of a soft object with a Franka Panda
# and an RGB-D camera. See README.md and docs/ARCHITECTURE.md.
cmake_minimum_required(VERSION 3.22)
project(femservo VERSION 0.1.0 LANGUAGES C CXX)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FemservoHelpers)
include(FemservoDependencies)

enable_testing()

# Common settings of every femservo target (C++17: Debian's ViSP 3.5 headers
# do not compile as C++20 with g++ 12). Warning and sanitizer flags live in
# CMakePresets.json.
add_library(femservo_options INTERFACE)
add_library(femservo::options ALIAS femservo_options)
target_compile_features(femservo_options INTERFACE cxx_std_17)
target_include_directories(femservo_options INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(femservo_options INTERFACE
  FEMSERVO_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  FEMSERVO_BINARY_DIR="${CMAKE_BINARY_DIR}")

# Header-only definitions the cores share (Vector6d, the rigid-transform
# check): always there, whatever FEMSERVO_COMPONENTS holds.
add_subdirectory(common)

# The parts to build. A lab machine that runs only some processes, or a
# developer working on one core, can build a subset, e.g.
#   cmake --preset dev -DFEMSERVO_COMPONENTS="fem_server;bench"
set(FEMSERVO_ALL_COMPONENTS lcmtypes fem_server robot_bridge controller perception procs tests bench)
set(FEMSERVO_COMPONENTS "${FEMSERVO_ALL_COMPONENTS}" CACHE STRING "Folders to build (default: all)")
foreach(component ${FEMSERVO_COMPONENTS})
  if(NOT component IN_LIST FEMSERVO_ALL_COMPONENTS)
    message(FATAL_ERROR "FEMSERVO_COMPONENTS: unknown component '${component}' (known: ${FEMSERVO_ALL_COMPONENTS})")
  endif()
endforeach()
# lcmtypes: message definitions, generated at build time
# fem_server: FEM core and tracking (pure) : femservo::fem
# robot_bridge: kinematics, limiter, modes, backends (pure) : femservo::bridge
# controller: control law (pure) : femservo::control
# perception: rendering, segmentation, markers (pure) : femservo::perception
# procs: LCM runtime, translators and the process binaries
# tests: process-level tests and the test harness
# bench: benchmarks (make bench)
foreach(component ${FEMSERVO_ALL_COMPONENTS})
  if(component IN_LIST FEMSERVO_COMPONENTS)
    add_subdirectory(${component})
  endif()
endforeach()

include(GNUInstallDirs)
include(FemservoInstall)

# libFuzzer targets, outside FEMSERVO_COMPONENTS: they need a clang build of
# their own (cmake --preset fuzz); see fuzz/CMakeLists.txt.
option(FEMSERVO_FUZZ "Build the libFuzzer targets in fuzz/ (clang only) and their ctest runs" OFF)
if(FEMSERVO_FUZZ)
  add_subdirectory(fuzz)
endif()

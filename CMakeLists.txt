cmake_minimum_required(VERSION 3.25)
project(locobench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LOCOBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LOCOBENCH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Project code builds without warnings; third-party headers are included as SYSTEM.
add_compile_options(-Wall -Wextra)

# Sanitizer and fuzzing builds (scripts/sanitize.sh, docs/building.md): every target instrumented, UBSan fatal so a
# test that triggers undefined behaviour fails.
set(LOCOBENCH_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(LOCOBENCH_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies coverage instrumentation)" OFF)
if(LOCOBENCH_SANITIZE)
  add_compile_options(-fsanitize=${LOCOBENCH_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${LOCOBENCH_SANITIZE})
endif()
if(LOCOBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LOCOBENCH_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
# Bullet: the float64 build only. Mixing BT_USE_DOUBLE_PRECISION with the float32 libraries breaks the ABI.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Where robots/ and suites/ live, so the command finds built-in robots by name from any working directory.
set(LOCOBENCH_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# The rooms to build, in dependency order (docs/architecture.md). A developer working on one room may configure with a
# subset closed under dependencies (-DLOCOBENCH_ROOMS="common;robots;terrains") so that another room's work in progress
# does not block them; a room whose dependency is left out stops the configuration with a message naming it.
set(LOCOBENCH_ALL_ROOMS common robots terrains sim policies metrics episodes reports train bench)
set(LOCOBENCH_ROOMS "" CACHE STRING "Rooms to build (empty: all of them)")
if(NOT LOCOBENCH_ROOMS)
  set(LOCOBENCH_ROOMS ${LOCOBENCH_ALL_ROOMS})
endif()

# locobench_room_needs(room...): every named room must be built too.
function(locobench_room_needs)
  get_filename_component(this_room "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  foreach(needed IN LISTS ARGN)
    if(NOT needed IN_LIST LOCOBENCH_ROOMS)
      message(FATAL_ERROR "room ${this_room} needs room ${needed}: add it to LOCOBENCH_ROOMS (${LOCOBENCH_ROOMS})")
    endif()
  endforeach()
endfunction()

foreach(room IN LISTS LOCOBENCH_ROOMS)
  add_subdirectory(${room})
endforeach()

# `cmake --install build --prefix P`: the binary in P/bin and the shipped data in P/share/locobench, where the
# installed binary finds it (common/data_root.h).
if("bench" IN_LIST LOCOBENCH_ROOMS)
  install(TARGETS locobench RUNTIME DESTINATION bin)
  install(DIRECTORY robots/ DESTINATION share/locobench/robots FILES_MATCHING PATTERN "*.urdf" PATTERN "*.json"
          PATTERN "*.md" PATTERN "*.stl" PATTERN "*.STL" PATTERN "*.dae" PATTERN "*.obj")
  install(DIRECTORY policies/ DESTINATION share/locobench/policies FILES_MATCHING PATTERN "*.json" PATTERN "*.onnx"
          PATTERN "*.md" PATTERN "LICENSE")
  install(DIRECTORY suites/ DESTINATION share/locobench/suites FILES_MATCHING PATTERN "*.json")
endif()

if(LOCOBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(LOCOBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()

# The benchmarks measure whole episodes: they need every room.
if(LOCOBENCH_BUILD_BENCHMARKS AND "bench" IN_LIST LOCOBENCH_ROOMS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

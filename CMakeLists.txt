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

# The rooms to build, in dependency order. A developer working on one room may configure with a subset
# (-DLOCOBENCH_ROOMS="common;robots;terrains") so that another room's work in progress does not block them.
set(LOCOBENCH_ROOMS "common;robots;terrains;sim;policies;metrics;reports;bench" CACHE STRING "Rooms to build")
foreach(room IN LISTS LOCOBENCH_ROOMS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt")
    add_subdirectory(${room})
  endif()
endforeach()

if(LOCOBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(LOCOBENCH_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt")
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

cmake_minimum_required(VERSION 3.25)
project(shutter VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SHUTTER_BUILD_TESTS "Build the unit tests" ON)
option(SHUTTER_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(SHUTTER_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# Debian's OpenImageIO CMake package names /usr/include/opencv4 without depending on OpenCV;
# its pkg-config file is clean.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_subdirectory(src)

if(SHUTTER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(SHUTTER_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(SHUTTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

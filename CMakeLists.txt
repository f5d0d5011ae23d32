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
option(SHUTTER_COMPOSITOR_TESTS
       "Build the tests that read files back with OpenImageIO and run Blender" ON)
option(SHUTTER_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(SHUTTER_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(SHUTTER_WERROR "Treat compiler warnings as errors" OFF)
option(SHUTTER_DCHECKS "Check internal preconditions (SHUTTER_DCHECK); on in Debug builds" OFF)
if(SHUTTER_DCHECKS OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_compile_definitions(SHUTTER_DCHECKS)
endif()
set(SHUTTER_FONT_DIR "/usr/share/fonts/truetype/dejavu" CACHE PATH
    "Folder holding DejaVuSans.ttf, for the labels of montages and demos")

include(GNUInstallDirs)

# The same warnings on every target: library, executable, tests, benchmarks and fuzzer.
# -Wno-psabi: GCC notes that a 64-byte vector passed by value changes the ABI without AVX-512;
# sampling/point_lanes.h's vectors live only in inlined code, so no ABI is ever involved.
function(shutter_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                         -Wno-missing-field-initializers
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>
                         $<$<BOOL:${SHUTTER_WERROR}>:-Werror>)
endfunction()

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
# EXRs are written with OpenEXR itself (io/exr_encoding.h says why).
find_package(OpenEXR 3 CONFIG REQUIRED)
# Cryptomatte's ids are MurmurHash3_32 hashes of part names.
pkg_check_modules(MURMURHASH REQUIRED IMPORTED_TARGET libmurmurhash)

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

install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shutter/scenes)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# One static library; the folders are its modules, the executable is a thin shell over app/.
file(GLOB_RECURSE SHUTTER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SHUTTER_SOURCES EXCLUDE REGEX ".*/app/main\\.cpp$")

add_library(shutter_lib STATIC ${SHUTTER_SOURCES})
target_include_directories(shutter_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# -Wno-psabi: GCC notes that a 64-byte vector passed by value changes the ABI without AVX-512;
# sampling/point_lanes.h's vectors live only in inlined code, so no ABI is ever involved.
target_compile_options(shutter_lib PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers
                       -Wno-psabi)
target_compile_definitions(shutter_lib PUBLIC
  SHUTTER_VERSION="${PROJECT_VERSION}"
  SHUTTER_FONT_DIR="/usr/share/fonts/truetype/dejavu")
target_link_libraries(shutter_lib PUBLIC
  embree TBB::tbb PkgConfig::OIIO tomlplusplus::tomlplusplus
  CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::LIBAV)

add_executable(shutter app/main.cpp)
target_link_libraries(shutter PRIVATE shutter_lib)

# One static library per module, linked in layers (docs/design.md):
#   core <- sampling, filter, scene <- render <- objects <- anim, io, analysis <- app
# and two plug-ins, oiio_plugin/ and libav_plugin/, that io loads at run time.
# A module's sources are every .cpp in its folder; the executable is a thin shell over app/.
function(shutter_module name)
  cmake_parse_arguments(MODULE "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*/app/main\\.cpp$")
  add_library(shutter_${name} STATIC ${sources})
  target_include_directories(shutter_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(shutter_${name} PUBLIC ${MODULE_DEPENDS})
  shutter_warnings(shutter_${name})
endfunction()

# toml++ is a compiled library on Debian; the fuzzer compiles it into the scene module instead,
# header-only, so that its parser is instrumented for coverage too.
if(SHUTTER_BUILD_FUZZERS)
  get_target_property(SHUTTER_TOML_INCLUDES tomlplusplus::tomlplusplus
                      INTERFACE_INCLUDE_DIRECTORIES)
  add_library(shutter_toml INTERFACE)
  target_include_directories(shutter_toml INTERFACE ${SHUTTER_TOML_INCLUDES})
  target_compile_definitions(shutter_toml INTERFACE TOML_HEADER_ONLY=1)
else()
  add_library(shutter_toml INTERFACE)
  target_link_libraries(shutter_toml INTERFACE tomlplusplus::tomlplusplus)
endif()

shutter_module(core)
shutter_module(sampling DEPENDS shutter_core)
shutter_module(filter DEPENDS shutter_core)
shutter_module(scene DEPENDS shutter_core shutter_toml)
shutter_module(render DEPENDS shutter_sampling shutter_filter shutter_scene embree TBB::tbb)
shutter_module(objects DEPENDS shutter_render)
shutter_module(io DEPENDS shutter_core PkgConfig::MURMURHASH OpenEXR::OpenEXR
               nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
shutter_module(anim DEPENDS shutter_render shutter_io)
shutter_module(analysis DEPENDS shutter_objects)
shutter_module(app DEPENDS shutter_anim shutter_analysis shutter_io shutter_objects
               CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
target_compile_definitions(shutter_app PRIVATE SHUTTER_VERSION="${PROJECT_VERSION}")
# Every app/ file includes CLI11, whose parsing is most of its compile time: compiled in
# batches, the header is read once a batch (a unity build), not once a file.
set_target_properties(shutter_app PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
target_compile_definitions(shutter_io PRIVATE SHUTTER_FONT_DIR="${SHUTTER_FONT_DIR}"
                           SHUTTER_OIIO_PLUGIN="$<TARGET_FILE:shutter_oiio>"
                           SHUTTER_LIBAV_PLUGIN="$<TARGET_FILE:shutter_libav>")

# OpenImageIO as a plug-in, loaded by io/image_codec.cpp on the first image read or written
# (io/image_codec.h says why). Installed where the loader looks: ../lib/shutter from bin/.
add_library(shutter_oiio MODULE oiio_plugin/oiio_image_codec.cpp)
target_include_directories(shutter_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shutter_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(shutter_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden)
shutter_warnings(shutter_oiio)
add_dependencies(shutter_io shutter_oiio)
install(TARGETS shutter_oiio LIBRARY DESTINATION lib/shutter)

# FFmpeg's libav* as a plug-in too, loaded by io/video_library.cpp on the first video written
# or read (io/video_library.h says why).
file(GLOB SHUTTER_LIBAV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libav_plugin/*.cpp)
add_library(shutter_libav MODULE ${SHUTTER_LIBAV_SOURCES})
target_include_directories(shutter_libav PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shutter_libav PRIVATE PkgConfig::LIBAV)
set_target_properties(shutter_libav PROPERTIES CXX_VISIBILITY_PRESET hidden)
shutter_warnings(shutter_libav)
add_dependencies(shutter_io shutter_libav)
install(TARGETS shutter_libav LIBRARY DESTINATION lib/shutter)

# Everything, for the tests, benchmarks and fuzzer.
add_library(shutter_lib INTERFACE)
target_link_libraries(shutter_lib INTERFACE shutter_app)

add_executable(shutter app/main.cpp)
target_link_libraries(shutter PRIVATE shutter_app)
shutter_warnings(shutter)
install(TARGETS shutter RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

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
shutter_module(sampling DEPENDS shutter_core TBB::tbb)
# The moving-bar model's judging loop runs in vector lanes (core/vector_clones.h): unfused, so
# that every clone gives the same bits (GCC fuses a·b + c in C++ by default wherever the target
# has FMA), and with floating-point operations that may not trap, without which GCC vectorises
# neither its comparisons nor its floor. Neither option changes a value.
set_source_files_properties(sampling/trial_points.cpp PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=off;-fno-trapping-math")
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

# A plug-in: every .cpp in `folder`, as libshutter_<name>.so linking `library`, which io
# loads at run time (io/plugin_library.h). Installed where the loader looks: ../lib/shutter
# from bin/.
function(shutter_plugin name folder library)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(shutter_${name} MODULE ${sources})
  target_include_directories(shutter_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(shutter_${name} PRIVATE ${library})
  set_target_properties(shutter_${name} PROPERTIES CXX_VISIBILITY_PRESET hidden)
  shutter_warnings(shutter_${name})
  add_dependencies(shutter_io shutter_${name})
  install(TARGETS shutter_${name} LIBRARY DESTINATION lib/shutter)
endfunction()

# OpenImageIO, loaded on the first image read or written (io/image_codec.h says why), and
# FFmpeg's libav*, on the first video (io/video_library.h).
shutter_plugin(oiio oiio_plugin PkgConfig::OIIO)
shutter_plugin(libav libav_plugin PkgConfig::LIBAV)

# Everything, for the tests, benchmarks and fuzzer.
add_library(shutter_lib INTERFACE)
target_link_libraries(shutter_lib INTERFACE shutter_app)

add_executable(shutter app/main.cpp)
target_link_libraries(shutter PRIVATE shutter_app)
shutter_warnings(shutter)
install(TARGETS shutter RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

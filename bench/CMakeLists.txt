find_package(benchmark REQUIRED)

add_executable(shutter_pattern_bench pattern_bench.cpp)
target_link_libraries(shutter_pattern_bench PRIVATE shutter_lib benchmark::benchmark)
# The motion-field bench reads the repository's scenes.
target_compile_definitions(shutter_pattern_bench
                           PRIVATE SHUTTER_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
shutter_warnings(shutter_pattern_bench)

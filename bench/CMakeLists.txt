find_package(benchmark REQUIRED)

add_executable(shutter_pattern_bench pattern_bench.cpp)
target_link_libraries(shutter_pattern_bench PRIVATE shutter_lib benchmark::benchmark)

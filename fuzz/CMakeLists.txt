# The scene loader under libFuzzer (clang only: configure with the `fuzz` preset, which
# instruments the whole library for coverage, toml++'s parser included: src/CMakeLists.txt).
add_executable(scene_loader_fuzzer scene_loader_fuzzer.cpp)
# The loader and what it builds on, not the commands: the fuzz build compiles only these.
target_link_libraries(scene_loader_fuzzer PRIVATE shutter_objects)
target_compile_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
shutter_warnings(scene_loader_fuzzer)

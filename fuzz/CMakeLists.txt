# The scene loader under libFuzzer (clang only: configure with the `fuzz` preset). toml++ is
# compiled header-only here so that its parser is instrumented for coverage too.
add_executable(scene_loader_fuzzer
  scene_loader_fuzzer.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/scene_loader.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/toml_reader.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/scene_characters.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/wheel.cpp)
target_include_directories(scene_loader_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(scene_loader_fuzzer PRIVATE TOML_HEADER_ONLY=1)
target_compile_options(scene_loader_fuzzer PRIVATE
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g -O1)
target_link_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)

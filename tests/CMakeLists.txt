find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SHUTTER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(shutter_tests ${SHUTTER_TEST_SOURCES})
target_link_libraries(shutter_tests PRIVATE shutter_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(shutter_tests PRIVATE
  SHUTTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHUTTER_BINARY="$<TARGET_FILE:shutter>")
add_dependencies(shutter_tests shutter)
gtest_discover_tests(shutter_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SHUTTER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(shutter_tests ${SHUTTER_TEST_SOURCES})
# GoogleTest's header is most of each test file's compile time: compiled in batches.
set_target_properties(shutter_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
target_link_libraries(shutter_tests PRIVATE shutter_lib GTest::gtest GTest::gtest_main)
shutter_warnings(shutter_tests)
target_compile_definitions(shutter_tests PRIVATE
  SHUTTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHUTTER_BINARY="$<TARGET_FILE:shutter>")
add_dependencies(shutter_tests shutter)
# NO_PRETTY_VALUES: a parameter without a printer would otherwise put its bytes in the name.
# The golden cases are read when the tests are listed: a new case relinks, so it is listed.
set_target_properties(shutter_tests PROPERTIES LINK_DEPENDS
                      ${CMAKE_CURRENT_SOURCE_DIR}/golden/cases.txt)
gtest_discover_tests(shutter_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 300)

# Files read back as compositors read them: OpenImageIO linked in (apart from shutter_tests,
# each of whose processes it would cost 0.4 s at start), and Blender run headless. Left out of
# the sanitizer build: Blender and OpenImageIO are not instrumented, and what shutter does for
# these tests the sanitizers see in shutter_tests (Passes.*).
if(SHUTTER_COMPOSITOR_TESTS)
  add_executable(shutter_compositor_tests compositor/compositor_test.cpp test_support.cpp)
  target_include_directories(shutter_compositor_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(shutter_compositor_tests PRIVATE shutter_lib PkgConfig::OIIO
                        nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  shutter_warnings(shutter_compositor_tests)
  target_compile_definitions(shutter_compositor_tests PRIVATE
    SHUTTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHUTTER_BINARY="$<TARGET_FILE:shutter>")
  add_dependencies(shutter_compositor_tests shutter)
  gtest_discover_tests(shutter_compositor_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()

# A single-node Slurm cluster started by the test itself (tests/slurm/array_test.sh); skipped,
# with the reason, where the scheduler cannot start. Serial: it runs its own daemons.
add_test(NAME Slurm.ArrayEqualsASingleProcess
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/array_test.sh $<TARGET_FILE:shutter>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.ArrayEqualsASingleProcess PROPERTIES
  SKIP_RETURN_CODE 77 LABELS slurm RUN_SERIAL TRUE TIMEOUT 300)

add_test(NAME Install.PutsShutterItsScenesAndLicenceInAPrefix
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(Install.PutsShutterItsScenesAndLicenceInAPrefix PROPERTIES TIMEOUT 120)

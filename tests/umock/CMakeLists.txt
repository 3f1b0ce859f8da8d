# Live sources on mocked devices (umockdev). Without libumockdev-dev the
# test binary is not built and one test says why it was skipped.
pkg_check_modules(UMOCKDEV IMPORTED_TARGET umockdev-1.0)
if(NOT UMOCKDEV_FOUND)
  add_test(NAME test-umock COMMAND ${CMAKE_COMMAND} -E echo "SKIP: libumockdev-dev is not installed")
  set_tests_properties(test-umock PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")
  return()
endif()
pkg_get_variable(UMOCKDEV_LIBDIR umockdev-1.0 libdir)

add_executable(test-umock main.cpp evdev_state.cpp mock_touchscreen.cpp live_frames.cpp
               child.cpp test_mock_sources.cpp test_mock_hotplug.cpp test_mock_cli.cpp test_mock_run.cpp ../daemon/trace_util.cpp)
target_include_directories(test-umock PRIVATE ${PROJECT_SOURCE_DIR}/tests/daemon)
target_link_libraries(test-umock PRIVATE Catch2::Catch2 fandeck_daemon PkgConfig::UMOCKDEV util)
add_dependencies(test-umock fandeck)
target_compile_definitions(test-umock PRIVATE
  FANDECK_TRACES="${PROJECT_SOURCE_DIR}/tests/traces"
  FANDECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FANDECK_BIN="$<TARGET_FILE:fandeck>"
  FANDECK_UMOCK_PRELOAD="${UMOCKDEV_LIBDIR}/libumockdev-preload.so.0")
catch_discover_tests(test-umock TEST_PREFIX "test-umock: "
                     PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")

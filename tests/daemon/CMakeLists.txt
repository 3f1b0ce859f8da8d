fandeck_add_test(test-input
  SOURCES trace_util.cpp test_decoder.cpp test_recordings.cpp test_traces.cpp test_gesture_traces.cpp
          test_pipeline.cpp test_trace_states.cpp test_fan_layout.cpp test_tour.cpp test_binding.cpp test_run.cpp test_rotation.cpp test_attract.cpp test_calibrate.cpp test_tuio.cpp test_tables.cpp test_reload.cpp
  LIBS fandeck_daemon)

# Live sources need a kernel: /dev/uinput. Where it is missing the test
# prints "SKIP:" and CTest reports it as skipped.
add_executable(test-live-sources trace_util.cpp test_live_sources.cpp)
target_link_libraries(test-live-sources PRIVATE fandeck_catch_main fandeck_daemon)
target_compile_definitions(test-live-sources PRIVATE FANDECK_TRACES="${PROJECT_SOURCE_DIR}/tests/traces")
add_test(NAME test-live-sources COMMAND test-live-sources)
set_tests_properties(test-live-sources PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")

# Hostile input: files that once crashed, hung or ballooned, written by the tests.
fandeck_add_test(test-hostile
  SOURCES trace_util.cpp test_hostile.cpp test_bounded.cpp test_faults.cpp
  LIBS fandeck_daemon)

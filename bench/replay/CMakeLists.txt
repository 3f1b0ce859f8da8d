add_executable(bench-replay bench_replay.cpp)
target_link_libraries(bench-replay PRIVATE fandeck_daemon)
target_compile_definitions(bench-replay PRIVATE
  FANDECK_TRACES="${PROJECT_SOURCE_DIR}/tests/traces"
  FANDECK_TOUR="${PROJECT_SOURCE_DIR}/daemon/data/tour.yml"
  FANDECK_BIN="$<TARGET_FILE:fandeck>")

add_executable(bench-decode bench_decode.cpp)
target_link_libraries(bench-decode PRIVATE fandeck_daemon)
target_compile_definitions(bench-decode PRIVATE FANDECK_TRACES="${PROJECT_SOURCE_DIR}/tests/traces")

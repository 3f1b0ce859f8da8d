add_executable(bench-read bench_read.cpp)
target_link_libraries(bench-read PRIVATE fandeck_daemon)

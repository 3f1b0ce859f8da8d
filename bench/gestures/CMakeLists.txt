add_executable(bench-gestures bench_gestures.cpp)
target_link_libraries(bench-gestures PRIVATE fandeck_gestures)
add_executable(bench-gestures-velocity bench_gestures_velocity.cpp)
target_link_libraries(bench-gestures-velocity PRIVATE fandeck_gestures)

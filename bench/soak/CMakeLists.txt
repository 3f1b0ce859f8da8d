# bench-soak: a simulated day at the table (soak.h), one JSON object.
find_package(nlohmann_json 3 REQUIRED)
add_executable(bench-soak bench_soak.cpp soak.cpp)
target_include_directories(bench-soak PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench-soak PRIVATE fandeck_daemon nlohmann_json::nlohmann_json)
# Smoke test: three simulated minutes keep the invariants (check_soak.cmake).
add_test(NAME "bench-soak: a short day ends with the fan at rest, no NaN, every field printed"
         COMMAND ${CMAKE_COMMAND} -DSOAK=$<TARGET_FILE:bench-soak> -DHOURS=0.05 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_soak.cmake)
# Six hours of seed 3, which once ended with bloomed families folding into
# the grid at the engine's speed cap (five visits left the fan moving).
add_test(NAME "bench-soak: six hours of seed 3 leave no visit with the fan still moving"
         COMMAND ${CMAKE_COMMAND} -DSOAK=$<TARGET_FILE:bench-soak> -DSEED=3 -DHOURS=6 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_soak.cmake)
# 21 hours of seed 4, where a flung bloomed blade, torn off, spun on at
# 2 850 px/s for minutes (its family's minimum gaps fed it).
add_test(NAME "bench-soak: 21 hours of seed 4 leave no torn-off blade spinning, no visit with the fan still moving"
         COMMAND ${CMAKE_COMMAND} -DSOAK=$<TARGET_FILE:bench-soak> -DSEED=4 -DHOURS=21 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_soak.cmake)

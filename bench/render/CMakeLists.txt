# bench-render: the cost of one frame of a 12x8 fan, CPU and GPU paths, 1080p and 4K.
find_package(nlohmann_json 3 REQUIRED)
add_executable(bench-render bench_render.cpp shade_costs.cpp)
target_include_directories(bench-render PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench-render PRIVATE fandeck_renderer nlohmann_json::nlohmann_json)

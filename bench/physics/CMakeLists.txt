# bench-physics: the engine against Box2D 2.4 on the same pivoted-blade rig,
# in the same process and run. Box2D is a benchmark-only dependency.
find_package(box2d REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED)
add_executable(bench-physics main.cpp)
target_link_libraries(bench-physics PRIVATE fandeck_physics box2d::box2d nlohmann_json::nlohmann_json)

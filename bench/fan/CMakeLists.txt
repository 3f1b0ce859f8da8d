# bench-fan: figures of the default fan deck (1 cover, 12 x 8 blades), one JSON object.
find_package(nlohmann_json 3 REQUIRED)
add_executable(bench-fan main.cpp)
target_link_libraries(bench-fan PRIVATE fandeck_physics nlohmann_json::nlohmann_json)

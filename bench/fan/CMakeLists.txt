# bench-fan: figures of the default fan deck (1 cover, 12 x 8 blades), one JSON object.
find_package(nlohmann_json 3 REQUIRED)
add_executable(bench-fan main.cpp classic.cpp settle.cpp feel.cpp detach.cpp bloom.cpp)
# The renderer only for its DrawList: the bloom's visibility is measured in the order it is drawn.
target_link_libraries(bench-fan PRIVATE fandeck_physics fandeck_renderer nlohmann_json::nlohmann_json)
# Not a timing: the scenarios still run and give every figure (bench-fan --quick checks).
add_test(NAME "bench-fan: every figure of the feel is measured" COMMAND bench-fan --quick)

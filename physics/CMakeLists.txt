# The UI physics engine and the fan deck on it. GLM and the standard library only.
find_package(glm REQUIRED)
add_library(fandeck_physics STATIC
  stiffness.cpp
  world.cpp
  world_step.cpp
  world_ride.cpp
  world_sleep.cpp
  world_order.cpp
  magic.cpp
  fan.cpp
  fan_adopt.cpp
  fan_flight.cpp
  fan_layout.cpp
  fan_rules.cpp
  catalogue.cpp
)
target_include_directories(fandeck_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fandeck_physics PUBLIC glm::glm)
# Bit-identical replays: no fused multiply-add contraction, no fast-math.
target_compile_options(fandeck_physics PRIVATE -ffp-contract=off)

fandeck_add_test(test-physics
  SOURCES test_world.cpp test_stiffness.cpp test_magic.cpp test_safety.cpp test_determinism.cpp test_misuse.cpp test_sleep.cpp
          test_fan.cpp test_fan_more.cpp test_fan_rest.cpp test_fan_adopt.cpp test_fan_toss.cpp test_fan_feel.cpp test_ride.cpp test_lighten.cpp
  LIBS fandeck_physics)

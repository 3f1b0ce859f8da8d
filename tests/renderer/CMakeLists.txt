fandeck_add_test(test-renderer
  SOURCES test_renderer.cpp test_blade_shape.cpp
  LIBS fandeck_renderer)

fandeck_add_test(test-renderer
  SOURCES test_renderer.cpp test_blade_shape.cpp test_text_cache.cpp test_bloom.cpp test_damage.cpp
    test_visibility.cpp
  LIBS fandeck_renderer fandeck_physics)

# The GPU path against the CPU reference, under SDL's offscreen driver (Mesa
# llvmpipe without a GPU); skipped, with the reason, where no GL context can
# be made.
add_executable(test-renderer-gpu test_same_picture.cpp)
target_link_libraries(test-renderer-gpu PRIVATE fandeck_catch_main fandeck_daemon)
target_compile_definitions(test-renderer-gpu PRIVATE FANDECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test-renderer-gpu TEST_PREFIX "test-renderer-gpu: "
  PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: " ENVIRONMENT "SDL_VIDEODRIVER=offscreen")

find_package(nlohmann_json 3 REQUIRED)
fandeck_add_test(test-present
  SOURCES test_idle_frames.cpp
  LIBS nlohmann_json::nlohmann_json fandeck_daemon)

# The CPU path's partial repaint against a whole repaint, on the tour.
fandeck_add_test(test-repaint
  SOURCES test_cpu_repaint.cpp
  LIBS fandeck_daemon)

# Draws a FanSnapshot with SDL2 (window, full screen, offscreen PNG).
add_library(fandeck_renderer INTERFACE)
target_include_directories(fandeck_renderer INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(fandeck_renderer INTERFACE fandeck_physics)

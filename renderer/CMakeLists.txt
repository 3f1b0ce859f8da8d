# Draws a FanSnapshot: blades, labels, cover and debug overlay, either
# rasterised on the CPU into an SDL surface (deterministic, no GPU or display
# needed) or composited on the GPU from cached layers through SDL_Renderer;
# saved as PNG or shown in a window / full screen.
find_package(SDL2 REQUIRED)
find_package(SDL2_ttf REQUIRED)
find_package(SDL2_image REQUIRED)

add_library(fandeck_renderer STATIC
  blade_shape.cpp
  canvas.cpp
  draw_list.cpp
  fan_painter.cpp
  font_path.cpp
  gpu_painter.cpp
  damage.cpp
  frame_damage.cpp
  layer.cpp
  overlay_painter.cpp
  renderer.cpp
  renderer_cpu.cpp
  renderer_gpu.cpp
  text.cpp
  visibility.cpp
)
target_include_directories(fandeck_renderer PUBLIC ${PROJECT_SOURCE_DIR})
# fandeck_physics only for physics/fan_snapshot.h (header-only contract).
target_link_libraries(fandeck_renderer PUBLIC
  fandeck_physics SDL2::SDL2 SDL2_ttf::SDL2_ttf SDL2_image::SDL2_image)

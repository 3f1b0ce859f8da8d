// Renderer: draws a FanSnapshot (and optionally the debug overlay) for one
// target, on one of two paths:
//   cpu  rasterises into an ARGB8888 canvas (deterministic, needs no display
//        or GPU: the reference); window targets upload it as a streaming
//        texture each frame.
//   gpu  an accelerated SDL_Renderer (opengl / opengles2) composites cached
//        layers (renderer/gpu_painter.h) into a target texture that keeps
//        the frame, so a draw repaints only what changed (renderer/damage.h);
//        windows copy it to the back buffer at present; offscreen it is read
//        back only for save_png / read_pixel / surface.
// `automatic` tries the GPU and falls back to the CPU, saying why in
// fallback_reason(). Both paths draw the same picture within a small
// tolerance (tests/renderer/test_same_picture.cpp).
//
// Draw order (renderer/fan_painter.h): blades in snapshot order, blades[0]
// lowest, each blade's sub-blades beneath it; the cover on top of them all;
// the overlay over everything.
//
// Coordinates: snapshot units are canvas pixels (x right, y down). On a high
// DPI window the canvas has the drawable's size, which can differ from the
// window's size in SDL coordinates: map mouse positions with pixel_density().
//
// SDL use: the CPU offscreen target initialises no SDL subsystem at all (it
// needs no display, GPU or video driver); the GPU offscreen target opens a
// hidden window for its context (SDL_VIDEODRIVER=offscreen needs no display);
// window targets initialise SDL_INIT_VIDEO
// (reference counted, released on destruction). The renderer never polls
// events: the daemon owns the event loop and, on SDL_WINDOWEVENT_SIZE_CHANGED
// for window_id(), calls update_output_size() and re-lays out the fan.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <glm/vec2.hpp>

#include "physics/fan_snapshot.h"
#include "renderer/damage.h"
#include "renderer/overlay.h"
#include "renderer/style.h"

struct SDL_Renderer;
struct SDL_Surface;
struct SDL_Texture;
struct SDL_Window;

namespace fandeck {

class Canvas;
class DrawList;
class GpuPainter;
class TextCache;

enum class Target {
  offscreen,   // a software surface only; save_png / read_pixel
  window,      // a resizable development window
  fullscreen,  // kiosk: SDL_WINDOW_FULLSCREEN_DESKTOP on the driver SDL picks (KMSDRM, Wayland, X11)
};

enum class Backend { cpu, gpu, automatic };

// "cpu", "gpu", "auto" (as on the command line and in [display] renderer).
const char* backend_name(Backend b);
bool parse_backend(const std::string& s, Backend& out);
// The line to log once about the path a renderer took ("renderer gpu (opengl)",
// or "renderer cpu: the GPU did not start: why").
std::string describe_backend(const class Renderer& r);

struct RendererOptions {
  Backend backend = Backend::cpu;  // the library's default is the reference; the daemon's is automatic
  Target target = Target::offscreen;
  int width = 1280;          // offscreen canvas / initial window size; fullscreen uses the display's mode
  int height = 800;
  std::string title = "fandeck";
  std::string font_path;     // DejaVuSans.ttf override; empty: FANDECK_FONT, then the usual places
  bool vsync = true;         // window targets: present synchronised with the refresh
  bool software = false;     // window targets: SDL's software renderer, no GPU (sets SDL_HINT_FRAMEBUFFER_ACCELERATION=0)
  int display = 0;           // fullscreen: display index
  bool hide_cursor = true;   // fullscreen only
  Style style;
};

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

class Renderer {
 public:
  // nullptr on failure, with the reason in *error. A missing font is not a
  // failure (labels are left out, font_path() is empty) unless
  // options.font_path names a file that cannot be read.
  static std::unique_ptr<Renderer> create(const RendererOptions& options, std::string* error = nullptr);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Paint the frame: what differs from the frame before (renderer/damage.h),
  // all of it after a new size or style or invalidate(). Window targets
  // first adopt the drawable's current size.
  void draw(const FanSnapshot& fan, const Overlay* overlay = nullptr);
  // Show the last drawn frame (window targets; waits for vsync when enabled).
  // Offscreen: nothing to do, returns true.
  bool present();
  // Wait until the GPU has finished the frame (benchmarks: counts the GPU's
  // work); nothing to do on the CPU path.
  void finish();
  std::uint64_t frames_presented() const { return presented_; }
  // The kept frame was lost (SDL_RENDER_TARGETS_RESET): the next draw paints
  // everything, and on the CPU path the next present uploads all of it.
  void invalidate();
  // Pixels the last draw() painted again: its damage, on either path.
  std::int64_t repainted_px() const;

  bool save_png(const std::string& path, std::string* error = nullptr) const;
  Rgba read_pixel(int x, int y) const;  // {0,0,0,0} outside the canvas

  // Offscreen: a new canvas of that size. Window: asks for that window size
  // (the canvas follows the drawable). False if the size is unusable.
  bool resize(int width, int height);
  // Window targets: adopt the drawable's size; true when it changed.
  bool update_output_size();

  int width() const;   // canvas pixels = snapshot units
  int height() const;
  float pixel_density() const;  // canvas pixels per window coordinate (1 offscreen)
  Target target() const { return options_.target; }
  SDL_Window* window() const { return window_; }
  std::uint32_t window_id() const;  // 0 offscreen
  const std::string& font_path() const;  // the font in use; empty when labels are off
  const SDL_Surface* surface() const;    // the canvas, ARGB8888
  Style& style() { return options_.style; }
  Backend backend() const { return gpu_ ? Backend::gpu : Backend::cpu; }  // the path in use
  const std::string& device_name() const { return device_; }  // "cpu", or SDL's renderer, e.g. "opengl"
  const std::string& fallback_reason() const { return fallback_; }  // automatic: why the GPU did not start

 private:
  explicit Renderer(const RendererOptions& options);
  bool open_window(std::string* error);
  bool make_texture();
  bool open_gpu(std::string* error);
  bool make_target();
  void read_back() const;
  void draw_cpu(const Overlay* overlay);
  bool upload_cpu();

  RendererOptions options_;
  mutable std::unique_ptr<Canvas> canvas_;  // GPU: the read-back copy, filled on demand
  std::unique_ptr<TextCache> text_;
  SDL_Window* window_ = nullptr;
  SDL_Renderer* sdl_renderer_ = nullptr;
  SDL_Texture* texture_ = nullptr;
  bool video_ = false;
  std::unique_ptr<DrawList> list_;
  std::unique_ptr<GpuPainter> gpu_;
  SDL_Texture* target_ = nullptr;  // GPU offscreen: what is drawn into
  mutable bool stale_ = false;     // GPU: canvas_ lags the last frame
  void (*gl_finish_)() = nullptr;
  // CPU: the canvas keeps the last frame; a draw paints again only its damage,
  // and a window uploads only what was painted since the last present.
  Damage cpu_damage_;
  Style cpu_style_{};
  std::uint64_t cpu_scene_ = 0;          // bumped when the style changes
  std::vector<Damage::Rect> unsent_;
  bool send_all_ = true;                 // the texture holds nothing yet (new, or its device was reset)
  std::uint64_t presented_ = 0;
  std::string device_ = "cpu", fallback_;
};

}  // namespace fandeck

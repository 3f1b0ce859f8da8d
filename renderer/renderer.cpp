#include "renderer/renderer.h"

#include <SDL.h>
#include <SDL_image.h>

#include "renderer/canvas.h"
#include "renderer/draw_list.h"
#include "renderer/fan_painter.h"
#include "renderer/font_path.h"
#include "renderer/gpu_painter.h"
#include "renderer/overlay_painter.h"
#include "renderer/text.h"

namespace fandeck {

namespace {
// Mesa's GL drivers leak at exit, from modules already unloaded (so no
// suppression can name them), and LeakSanitizer would fail every run:
// sanitizer builds never load them and draw on the CPU into SDL's software
// renderer.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
}  // namespace


namespace {

void set_error(std::string* error, std::string what) {
  if (error) *error = std::move(what);
}

std::string sdl_error(const char* what) { return std::string(what) + ": " + SDL_GetError(); }

}  // namespace

Renderer::Renderer(const RendererOptions& options) : options_(options), list_(std::make_unique<DrawList>()) {}

const char* backend_name(Backend b) {
  switch (b) {
    case Backend::cpu: return "cpu";
    case Backend::gpu: return "gpu";
    case Backend::automatic: return "auto";
  }
  return "auto";
}

bool parse_backend(const std::string& s, Backend& out) {
  for (Backend b : {Backend::cpu, Backend::gpu, Backend::automatic})
    if (s == backend_name(b)) {
      out = b;
      return true;
    }
  return false;
}

std::unique_ptr<Renderer> Renderer::create(const RendererOptions& options, std::string* error) {
  std::unique_ptr<Renderer> r(new Renderer(options));
  FontFiles fonts = find_fonts(options.font_path);
  if (!options.font_path.empty() && fonts.regular.empty()) {
    set_error(error, "font " + options.font_path + ": cannot be read");
    return nullptr;
  }
  r->text_ = std::make_unique<TextCache>(std::move(fonts));

  if (options.backend != Backend::cpu) {
    std::string why;
    if (kSanitized)
      why = "sanitizer build: the GL driver's leaks would fail LeakSanitizer";
    else if (r->open_gpu(&why))
      return r;
    if (options.backend == Backend::gpu) {
      set_error(error, "GPU renderer: " + why);
      return nullptr;
    }
    // Automatic: start again on the CPU, from a clean slate.
    RendererOptions cpu = options;
    cpu.backend = Backend::cpu;
    r.reset();
    auto fallback = create(cpu, error);
    if (fallback) fallback->fallback_ = why;
    return fallback;
  }
  if (options.target == Target::offscreen) {
    r->canvas_ = Canvas::create(options.width, options.height);
    if (!r->canvas_) {
      set_error(error, "offscreen canvas " + std::to_string(options.width) + "x" +
                           std::to_string(options.height) + ": unusable size or out of memory");
      return nullptr;
    }
    return r;
  }
  if (!r->open_window(error)) return nullptr;
  return r;
}

bool Renderer::open_window(std::string* error) {
  // Software means no GPU at all: otherwise SDL may open an OpenGL context
  // just to decide how to back the window surface.
  if (options_.software || kSanitized) SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
  // KMSDRM: two buffers, not three, so a frame reaches the panel one refresh sooner.
  SDL_SetHint(SDL_HINT_VIDEO_DOUBLE_BUFFER, "1");
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    set_error(error, sdl_error("SDL video"));
    return false;
  }
  video_ = true;
  const bool full = options_.target == Target::fullscreen;
  int w = options_.width, h = options_.height;
  Uint32 flags = SDL_WINDOW_ALLOW_HIGHDPI;
  int x = SDL_WINDOWPOS_CENTERED, y = SDL_WINDOWPOS_CENTERED;
  if (options_.target == Target::offscreen) {  // GPU offscreen: the window only carries the context
    flags = SDL_WINDOW_HIDDEN;
    w = h = 16;
  } else if (full) {
    flags |= SDL_WINDOW_FULLSCREEN_DESKTOP;
    x = y = static_cast<int>(SDL_WINDOWPOS_CENTERED_DISPLAY(options_.display));
    SDL_DisplayMode mode;
    if (SDL_GetDesktopDisplayMode(options_.display, &mode) == 0) w = mode.w, h = mode.h;
  } else {
    flags |= SDL_WINDOW_RESIZABLE;
  }
  if (w <= 0 || h <= 0) {
    set_error(error, "window size " + std::to_string(w) + "x" + std::to_string(h) + ": unusable");
    return false;
  }
  window_ = SDL_CreateWindow(options_.title.c_str(), x, y, w, h, flags);
  if (!window_) {
    set_error(error, sdl_error("SDL window"));
    return false;
  }
  const bool gpu = options_.backend != Backend::cpu;
  if ((!options_.software && !kSanitized) || gpu) sdl_renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_ACCELERATED);
  if (!sdl_renderer_ && !gpu) sdl_renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
  if (!sdl_renderer_) {
    set_error(error, sdl_error("SDL renderer"));
    return false;
  }
  // The swap interval once the context exists (a flag at creation is
  // applied before some drivers have one).
  SDL_RenderSetVSync(sdl_renderer_, options_.vsync && options_.target != Target::offscreen ? 1 : 0);
  if (full && options_.hide_cursor) SDL_ShowCursor(SDL_DISABLE);
  if (options_.target == Target::offscreen) return true;
  if (!update_output_size() && !canvas_) {
    set_error(error, sdl_error("window canvas"));
    return false;
  }
  return true;
}

Renderer::~Renderer() {
  gpu_.reset();  // its textures go before the renderer
  if (target_) SDL_DestroyTexture(target_);
  if (texture_) SDL_DestroyTexture(texture_);
  if (sdl_renderer_) SDL_DestroyRenderer(sdl_renderer_);
  if (window_) SDL_DestroyWindow(window_);
  canvas_.reset();
  text_.reset();
  if (video_) SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

bool Renderer::make_texture() {
  if (texture_) SDL_DestroyTexture(texture_);
  texture_ = nullptr;
  if (options_.backend != Backend::cpu) return true;  // the GPU path draws straight to the window
  texture_ = SDL_CreateTexture(sdl_renderer_, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_STREAMING,
                               canvas_->width(), canvas_->height());
  send_all_ = true;
  return texture_ != nullptr;
}

bool Renderer::update_output_size() {
  if (!sdl_renderer_ || options_.target == Target::offscreen) return false;
  int w = 0, h = 0;
  if (SDL_GetRendererOutputSize(sdl_renderer_, &w, &h) != 0 || w <= 0 || h <= 0) return false;
  if (canvas_ && canvas_->width() == w && canvas_->height() == h) return false;
  auto next = Canvas::create(w, h);
  if (!next) return false;  // keep drawing at the old size rather than not at all
  canvas_ = std::move(next);
  cpu_damage_.invalidate();  // a new canvas holds no frame
  make_texture();
  if (gpu_) make_target();
  return true;
}

bool Renderer::resize(int width, int height) {
  if (width <= 0 || height <= 0) return false;
  if (options_.target == Target::offscreen) {
    auto next = Canvas::create(width, height);
    if (!next) return false;
    canvas_ = std::move(next);
    cpu_damage_.invalidate();
    options_.width = width, options_.height = height;
    return !gpu_ || make_target();
  }
  if (options_.target == Target::fullscreen) return false;  // the display decides
  SDL_SetWindowSize(window_, width, height);
  update_output_size();
  return true;
}

void Renderer::draw(const FanSnapshot& fan, const Overlay* overlay) {
  if (options_.target != Target::offscreen) update_output_size();
  if (!canvas_) return;
  list_->build(fan, options_.style);
  if (gpu_) {
    // Into the target that keeps the frame, so only what changed is drawn;
    // without one, the back buffer's content is undefined after a swap.
    if (target_) SDL_SetRenderTarget(sdl_renderer_, target_);
    else gpu_->invalidate();
    gpu_->draw(*list_, overlay, options_.style, canvas_->width(), canvas_->height());
    stale_ = true;
    return;
  }
  draw_cpu(overlay);
}

bool Renderer::present() {
  if (options_.target == Target::offscreen) {
    ++presented_;
    return true;
  }
  if (!canvas_) return false;
  if (!gpu_) {
    if (!upload_cpu()) return false;
    SDL_RenderCopy(sdl_renderer_, texture_, nullptr, nullptr);
  } else if (target_) {
    SDL_SetRenderTarget(sdl_renderer_, nullptr);
    SDL_RenderCopy(sdl_renderer_, target_, nullptr, nullptr);
  }
  SDL_RenderPresent(sdl_renderer_);
  ++presented_;
  return true;
}

bool Renderer::save_png(const std::string& path, std::string* error) const {
  read_back();
  if (!canvas_) {
    set_error(error, path + ": nothing drawn");
    return false;
  }
  if (IMG_SavePNG(canvas_->surface(), path.c_str()) != 0) {
    set_error(error, path + ": " + IMG_GetError());
    return false;
  }
  return true;
}

Rgba Renderer::read_pixel(int x, int y) const {
  if (!canvas_ || x < 0 || y < 0 || x >= canvas_->width() || y >= canvas_->height()) return {};
  read_back();
  const std::uint32_t p = canvas_->row(y)[x];
  return {static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8),
          static_cast<std::uint8_t>(p), static_cast<std::uint8_t>(p >> 24)};
}

int Renderer::width() const { return canvas_ ? canvas_->width() : 0; }
int Renderer::height() const { return canvas_ ? canvas_->height() : 0; }

std::int64_t Renderer::repainted_px() const {
  return gpu_ ? gpu_->damage().area() : cpu_damage_.area();
}

float Renderer::pixel_density() const {
  if (!window_ || !canvas_) return 1.0f;
  int w = 0, h = 0;
  SDL_GetWindowSize(window_, &w, &h);
  return w > 0 ? static_cast<float>(canvas_->width()) / w : 1.0f;
}

std::uint32_t Renderer::window_id() const { return window_ ? SDL_GetWindowID(window_) : 0; }
const std::string& Renderer::font_path() const {
  static const std::string none;
  return text_->available() ? text_->files().regular : none;
}
const SDL_Surface* Renderer::surface() const {
  read_back();
  return canvas_ ? canvas_->surface() : nullptr;
}

}  // namespace fandeck

// The Renderer's GPU path: context, offscreen target, read-back and finish.
#include <SDL.h>

#include "renderer/canvas.h"
#include "renderer/gpu_painter.h"
#include "renderer/renderer.h"

namespace fandeck {

std::string describe_backend(const Renderer& r) {
  if (r.backend() == Backend::gpu) return "renderer gpu (" + r.device_name() + ")";
  if (!r.fallback_reason().empty()) return "renderer cpu: the GPU did not start: " + r.fallback_reason();
  return "renderer cpu";
}

bool Renderer::open_gpu(std::string* error) {
  if (!open_window(error)) return false;
  SDL_RendererInfo info{};
  if (SDL_GetRendererInfo(sdl_renderer_, &info) != 0) {
    if (error) *error = std::string("SDL renderer info: ") + SDL_GetError();
    return false;
  }
  device_ = info.name ? info.name : "?";
  if (!(info.flags & SDL_RENDERER_ACCELERATED) || device_ == "software") {
    if (error) *error = "no accelerated SDL renderer (SDL gave " + device_ + ")";
    return false;
  }
  if (options_.target == Target::offscreen) {
    canvas_ = Canvas::create(options_.width, options_.height);
    if (!canvas_ || !make_target()) {
      if (error) *error = "offscreen target " + std::to_string(options_.width) + "x" +
                          std::to_string(options_.height) + ": " + SDL_GetError();
      return false;
    }
  }
  gl_finish_ = reinterpret_cast<void (*)()>(SDL_GL_GetProcAddress("glFinish"));
  gpu_ = std::make_unique<GpuPainter>(sdl_renderer_, *text_);
  // A window's frame is kept in a target texture too (copied to the back
  // buffer at present): without one, every frame is drawn whole.
  if (options_.target != Target::offscreen && canvas_) make_target();
  return true;
}

bool Renderer::make_target() {
  if (target_) SDL_DestroyTexture(target_);
  target_ = SDL_CreateTexture(sdl_renderer_, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_TARGET, canvas_->width(),
                              canvas_->height());
  if (target_) SDL_SetTextureBlendMode(target_, SDL_BLENDMODE_NONE);  // copied whole to the window
  if (gpu_) gpu_->invalidate();  // a new texture holds no frame yet
  return target_ != nullptr;
}

void Renderer::invalidate() {
  if (gpu_) gpu_->invalidate();
  cpu_damage_.invalidate();
  send_all_ = true;
}

void Renderer::read_back() const {
  if (!gpu_ || !stale_ || !canvas_) return;
  SDL_Surface* s = canvas_->surface();
  if (target_) SDL_SetRenderTarget(sdl_renderer_, target_);  // the frame, not the back buffer
  SDL_RenderReadPixels(sdl_renderer_, nullptr, SDL_PIXELFORMAT_ARGB8888, s->pixels, s->pitch);
  stale_ = false;
}

void Renderer::finish() {
  if (!gpu_) return;
  SDL_RenderFlush(sdl_renderer_);
  if (gl_finish_) gl_finish_();
}

}  // namespace fandeck

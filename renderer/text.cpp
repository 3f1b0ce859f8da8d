#include "renderer/text.h"

#include <SDL.h>
#include <SDL_ttf.h>

namespace fandeck {

namespace {

constexpr std::size_t kMaxMasks = 2048;  // plenty for a catalogue; cleared beyond (each of the two maps)
constexpr const char* kEllipsis = "\xE2\x80\xA6";

void drop_last_code_point(std::string& s) {
  while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();
  if (!s.empty()) s.pop_back();
}

}  // namespace

TextCache::TextCache(FontFiles files) : files_(std::move(files)) {
  ttf_ready_ = TTF_Init() == 0;  // reference counted by SDL_ttf
}

TextCache::~TextCache() {
  for (auto& [key, f] : fonts_)
    if (f) TTF_CloseFont(f);
  if (ttf_ready_) TTF_Quit();
}

TTF_Font* TextCache::font(int px, bool bold) {
  const auto key = std::make_pair(px, bold);
  if (auto it = fonts_.find(key); it != fonts_.end()) return it->second;
  const std::string& path = bold ? files_.bold : files_.regular;
  TTF_Font* f = TTF_OpenFont(path.c_str(), px);  // point size at 72 dpi = pixels
  if (f) TTF_SetFontHinting(f, TTF_HINTING_LIGHT);
  fonts_[key] = f;  // a failure is remembered too, so it is not retried each frame
  return f;
}

// Masks are cached by what they show (size, weight, the text as drawn), not
// by the room offered: a blade's room changes with every stretch of its rod,
// and keyed by it, one label became hundreds of identical masks over a day.
const TextMask* TextCache::get(const std::string& text, int px, bool bold, int max_width) {
  if (!available() || text.empty() || px < 4 || px > 512) return nullptr;
  const std::string face = std::to_string(px) + (bold ? "b:" : "r:");
  const TextMask* whole = render(face, text, px, bold);
  if (!whole || max_width <= 0 || whole->advance <= max_width) return whole;
  // Too long for the room: shortened with an ellipsis, found once per room.
  const std::string room = face + std::to_string(max_width) + ":" + text;
  auto it = shortened_.find(room);
  if (it == shortened_.end()) {
    if (shortened_.size() >= kMaxMasks) shortened_.clear();
    it = shortened_.emplace(room, shorten(text, px, bold, max_width)).first;
  }
  return it->second.empty() ? nullptr : render(face, it->second, px, bold);
}

std::string TextCache::shorten(const std::string& text, int px, bool bold, int max_width) {
  TTF_Font* f = font(px, bold);
  if (!f) return {};
  std::string base = text, shown;
  int w = 0, h = 0;
  do {
    drop_last_code_point(base);
    while (!base.empty() && base.back() == ' ') base.pop_back();
    shown = base + kEllipsis;
    if (TTF_SizeUTF8(f, shown.c_str(), &w, &h) != 0) return {};
  } while (!base.empty() && w > max_width);
  return base.empty() || w > max_width ? std::string() : shown;
}

const TextMask* TextCache::render(const std::string& face, const std::string& shown, int px, bool bold) {
  const std::string key = face + shown;
  if (auto it = masks_.find(key); it != masks_.end()) return it->second.w > 0 ? &it->second : nullptr;
  if (masks_.size() >= kMaxMasks) masks_.clear();

  TextMask& mask = masks_[key];  // stays empty (w == 0) if nothing can be drawn
  TTF_Font* f = font(px, bold);
  int w = 0, h = 0;
  if (!f || TTF_SizeUTF8(f, shown.c_str(), &w, &h) != 0) return nullptr;
  SDL_Surface* rendered = TTF_RenderUTF8_Blended(f, shown.c_str(), SDL_Color{255, 255, 255, 255});
  if (!rendered) return nullptr;
  SDL_Surface* argb = SDL_ConvertSurfaceFormat(rendered, SDL_PIXELFORMAT_ARGB8888, 0);
  SDL_FreeSurface(rendered);
  if (!argb) return nullptr;
  mask.w = argb->w;
  mask.h = argb->h;
  mask.advance = w;
  mask.ascent = TTF_FontAscent(f);
  mask.alpha.assign(static_cast<std::size_t>(mask.w + 2) * (mask.h + 2), 0);
  for (int y = 0; y < mask.h; ++y) {
    const auto* src = reinterpret_cast<const std::uint32_t*>(static_cast<const std::uint8_t*>(argb->pixels) +
                                                             static_cast<std::ptrdiff_t>(y) * argb->pitch);
    for (int x = 0; x < mask.w; ++x)
      mask.alpha[static_cast<std::size_t>(y + 1) * (mask.w + 2) + (x + 1)] = static_cast<std::uint8_t>(src[x] >> 24);
  }
  SDL_FreeSurface(argb);
  return mask.w > 0 ? &mask : nullptr;
}

}  // namespace fandeck

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include <SDL.h>
#include <SDL_image.h>
#include <catch2/catch.hpp>
#include <glm/trigonometric.hpp>

#include "renderer/blade_shape.h"
#include "renderer/fan_painter.h"
#include "renderer/overlay_painter.h"
#include "renderer/renderer.h"
#include "tests/renderer/sample_fan.h"

using namespace fandeck;

namespace {

constexpr int kW = 800, kH = 600;
constexpr std::array<std::uint8_t, 3> kBlue{0x3a, 0x64, 0x9a};
constexpr std::array<std::uint8_t, 3> kLinen{0xf0, 0xea, 0xdc};
constexpr std::array<std::uint8_t, 3> kOchre{0xc8, 0xa0, 0x40};

std::unique_ptr<Renderer> offscreen(int w = kW, int h = kH, Style style = {}) {
  RendererOptions o;
  o.width = w, o.height = h;
  o.style = style;
  std::string error;
  auto r = Renderer::create(o, &error);
  INFO(error);
  REQUIRE(r);
  return r;
}

Rgba rgba(std::array<std::uint8_t, 3> c) { return {c[0], c[1], c[2], 255}; }
Rgba rgba(Colour c) { return {c.r, c.g, c.b, 255}; }
int luma(Rgba p) { return (p.r * 299 + p.g * 587 + p.b * 114) / 1000; }
int diff(Rgba a, Rgba b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b); }

FanSnapshot one_blade(BladeSnapshot b) {
  FanSnapshot f;
  f.cover.width_px = 0;  // no cover
  f.blades.push_back(std::move(b));
  return f;
}

glm::vec2 along(const BladeSnapshot& b, float u) {
  const float a = glm::radians(b.angle_deg);
  return b.pivot + glm::vec2{std::cos(a), std::sin(a)} * u;
}

Rgba at(const Renderer& r, glm::vec2 p) {
  return r.read_pixel(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
}

bool same_pixels(const SDL_Surface* a, const SDL_Surface* b) {
  if (a->w != b->w || a->h != b->h) return false;
  for (int y = 0; y < a->h; ++y)
    if (std::memcmp(static_cast<const std::uint8_t*>(a->pixels) + y * a->pitch,
                    static_cast<const std::uint8_t*>(b->pixels) + y * b->pitch, static_cast<std::size_t>(a->w) * 4))
      return false;
  return true;
}

}  // namespace

TEST_CASE("renderer: blade colour inside the blade, background outside") {
  auto r = offscreen();
  FanSnapshot empty = one_blade({});
  empty.blades.clear();
  r->draw(empty);
  const Rgba bg_far = r->read_pixel(60, 60), bg_near = r->read_pixel(700, 560);

  for (float angle : {0.0f, 27.0f, -40.0f}) {
    const BladeSnapshot b = sample::blade(0, "", kBlue, {150, 320}, angle, 420, 80);
    r->draw(one_blade(b));
    for (float u : {40.0f, 150.0f, 300.0f, 400.0f}) CHECK(at(*r, along(b, u)) == rgba(kBlue));
    CHECK(r->read_pixel(60, 60) == bg_far);  // far from the blade and its shadow
    CHECK(r->read_pixel(700, 560) == bg_near);
    CHECK(r->read_pixel(60, 60).a == 255);
  }
}

TEST_CASE("renderer: later blades are drawn over earlier ones") {
  auto r = offscreen();
  FanSnapshot f = one_blade(sample::blade(0, "", kBlue, {150, 320}, 0, 420, 80));
  f.blades.push_back(sample::blade(1, "", kOchre, {150, 320}, 0, 420, 80));
  r->draw(f);
  CHECK(r->read_pixel(400, 320) == rgba(kOchre));
  std::swap(f.blades[0], f.blades[1]);
  r->draw(f);
  CHECK(r->read_pixel(400, 320) == rgba(kBlue));
}

TEST_CASE("renderer: the cover is drawn on top, in its darkened colour, with a title") {
  auto r = offscreen();
  FanSnapshot f = one_blade(sample::blade(0, "", kLinen, {150, 320}, 0, 420, 80));
  f.cover = sample::blade(-1, "", {0x5a, 0x70, 0xa0}, {150, 320}, 0, 420, 80);
  r->draw(f);
  const Colour cover = cover_fill(r->style(), Colour{0x5a, 0x70, 0xa0});
  CHECK(cover == Colour{0x32, 0x3e, 0x58});  // 0.55 of the catalogue colour
  CHECK(r->read_pixel(250, 320) == rgba(cover));
  CHECK(r->read_pixel(250, 320) != rgba(kLinen));

  // The rim: an inset line 5 px inside the outline, lighter than the fill.
  const BladeShape shape = *BladeShape::from(f.cover, r->style().pivot_width_ratio);
  int rim_y = 320;
  for (int y = 320; y > 270; --y)
    if (std::abs(shape.distance({500.5f, y + 0.5f}) + 5) < std::abs(shape.distance({500.5f, rim_y + 0.5f}) + 5))
      rim_y = y;
  CHECK(luma(r->read_pixel(500, rim_y)) > luma(rgba(cover)) + 20);

  f.cover.label = "fandeck";
  r->draw(f);
  const Colour ink = title_colour(r->style(), cover);
  CHECK(contrast_ratio(ink, cover) >= 4.5);
  int title = 0;
  for (int y = 290; y < 350; ++y)
    for (int x = 160; x < 570; ++x)
      if (diff(r->read_pixel(x, y), rgba(ink)) < 30) ++title;
  CHECK(title > 80);
}

TEST_CASE("renderer: labels are drawn inside their blade in a contrasting colour") {
  const Style style;
  CHECK(label_colour(style, Colour{kBlue[0], kBlue[1], kBlue[2]}) == style.text_light);
  CHECK(label_colour(style, Colour{kLinen[0], kLinen[1], kLinen[2]}) == style.text_dark);

  auto r = offscreen();
  if (r->font_path().empty()) FAIL("no DejaVuSans.ttf found: install fonts-dejavu-core");
  for (const char* label : {"Harbour Blue", "A label far too long to fit on any blade of this fan deck"})
  for (auto colour : {kBlue, kLinen}) {
    INFO(label);
    BladeSnapshot b = sample::blade(0, "", colour, {150, 320}, 0, 420, 80);
    r->draw(one_blade(b));
    std::vector<Rgba> plain;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) plain.push_back(r->read_pixel(x, y));

    b.label = label;
    r->draw(one_blade(b));
    const Colour text = label_colour(r->style(), Colour{colour[0], colour[1], colour[2]});
    const BladeShape shape = *BladeShape::from(b, r->style().pivot_width_ratio);
    int changed = 0, text_coloured = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const Rgba p = r->read_pixel(x, y);
        if (p == plain[static_cast<std::size_t>(y) * kW + x]) continue;
        ++changed;
        CHECK(shape.distance({x + 0.5f, y + 0.5f}) < -1.0f);  // never outside the blade
        if (diff(p, rgba(text)) < 30) ++text_coloured;
      }
    CHECK(changed > 300);
    CHECK(text_coloured > 150);
  }
}

TEST_CASE("renderer: a label reads upright whichever way its blade points") {
  auto r = offscreen();
  if (r->font_path().empty()) FAIL("no DejaVuSans.ttf found: install fonts-dejavu-core");
  // "TTTT": the bars are at the top of the letters, so the ink's centre lies
  // on the text's upper side. Upright means that side faces screen-up.
  for (float angle : {0.0f, 35.0f, 150.0f, 180.0f, 215.0f, -60.0f, -120.0f}) {
    BladeSnapshot b = sample::blade(0, "", kLinen, {400, 300}, angle, 280, 80);
    r->draw(one_blade(b));
    std::vector<Rgba> plain;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) plain.push_back(r->read_pixel(x, y));
    b.label = "TTTT";
    r->draw(one_blade(b));
    const BladeShape shape = *BladeShape::from(b, r->style().pivot_width_ratio);
    const glm::vec2 up = shape.normal().y < 0 ? shape.normal() : -shape.normal();
    double sum = 0, weight = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const int w = diff(r->read_pixel(x, y), plain[static_cast<std::size_t>(y) * kW + x]);
        if (!w) continue;
        sum += w * glm::dot(glm::vec2{x + 0.5f, y + 0.5f} - shape.pivot(), up);
        weight += w;
      }
    INFO("angle " << angle);
    REQUIRE(weight > 0);            // the label is there
    CHECK(sum / weight > 2.0);      // and its top faces up
  }
}

TEST_CASE("renderer: an outline separates overlapping blades of the same colour") {
  // Blade 1 (8 degrees) lies over blade 0 (0 degrees); scan across blade 1's
  // upper edge where it crosses blade 0.
  FanSnapshot f = one_blade(sample::blade(0, "", kOchre, {100, 300}, 0, 500, 80));
  f.blades.push_back(sample::blade(1, "", kOchre, {100, 300}, 8, 500, 80));
  const int x = static_cast<int>(100 + 400 * std::cos(glm::radians(8.0f)));
  auto min_luma = [&](const Renderer& r) {
    int lo = 255;
    for (int y = 300; y <= 338; ++y) lo = std::min(lo, luma(r.read_pixel(x, y)));
    return lo;
  };
  auto with = offscreen();
  with->draw(f);
  CHECK(min_luma(*with) < luma(rgba(kOchre)) - 25);

  Style flat;
  flat.outline_px = 0;
  flat.shadow_alpha = 0;
  auto without = offscreen(kW, kH, flat);
  without->draw(f);
  CHECK(min_luma(*without) == luma(rgba(kOchre)));  // nothing tells them apart
}

TEST_CASE("renderer: sub-blades are drawn beneath their parent, hidden ones change nothing") {
  auto r = offscreen();
  BladeSnapshot parent = sample::blade(0, "", kBlue, {150, 320}, 0, 420, 80);
  r->draw(one_blade(parent));
  const SDL_Surface* s = r->surface();
  std::vector<std::uint8_t> alone(static_cast<const std::uint8_t*>(s->pixels),
                                  static_cast<const std::uint8_t*>(s->pixels) + s->pitch * s->h);

  BladeSnapshot collapsed = sample::blade(1, "Blue 1", kLinen, {150, 320}, 0, 380, 64);
  parent.children.push_back(collapsed);
  r->draw(one_blade(parent));
  CHECK(std::memcmp(alone.data(), s->pixels, alone.size()) == 0);

  BladeSnapshot bloomed = sample::blade(2, "", kOchre, {150, 320}, 25, 380, 64);
  parent.children.push_back(bloomed);
  parent.expanded = true;
  r->draw(one_blade(parent));
  CHECK(at(*r, along(bloomed, 330)) == rgba(kOchre));
  CHECK(at(*r, along(parent, 100)) == rgba(kBlue));  // the parent stays on top
}

TEST_CASE("renderer: the overlay draws touch points, their ids and the stats panel") {
  auto r = offscreen();
  const FanSnapshot f = sample::open_fan(kW, kH, 6);
  r->draw(f);
  const Rgba under_touch = r->read_pixel(600 + 14, 400), panel = r->read_pixel(30, 40);
  const Rgba far = r->read_pixel(400, 500);

  Overlay o;
  o.touches = {{3, {200, 300}}, {12, {600, 400}}};
  o.gesture = "drag";
  o.fps = 59.9;
  o.latency_ms = 8.25;
  r->draw(f, &o);
  const Rgba touch = rgba(r->style().touch);
  CHECK(r->read_pixel(200, 300) == touch);
  CHECK(r->read_pixel(600, 400) == touch);
  CHECK(diff(r->read_pixel(600 + static_cast<int>(kTouchRadiusPx), 400), touch) < 60);  // the ring
  CHECK(luma(r->read_pixel(600 + 14, 400)) > luma(under_touch));  // the translucent disc
  CHECK(luma(r->read_pixel(30, 40)) < luma(panel));               // the dark stats panel
  CHECK(r->read_pixel(400, 500) == far);

  // The id and the gesture name are text: changing them changes pixels.
  auto region_differs = [&](const Overlay& a, const Overlay& b, int x0, int y0, int x1, int y1) {
    r->draw(f, &a);
    std::vector<Rgba> first;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) first.push_back(r->read_pixel(x, y));
    r->draw(f, &b);
    std::size_t i = 0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += r->read_pixel(x, y) != first[i++];
    return n;
  };
  if (r->font_path().empty()) FAIL("no DejaVuSans.ttf found: install fonts-dejavu-core");
  Overlay other = o;
  other.touches[1].id = 47;
  CHECK(region_differs(o, other, 610, 360, 660, 390) > 10);
  other = o;
  other.gesture = "flick";
  CHECK(region_differs(o, other, 12, 12, 250, 90) > 10);
  other = o;
  other.fps = -1;  // unknown
  CHECK(region_differs(o, other, 12, 12, 250, 90) > 10);
}

TEST_CASE("renderer: PNG written and read back gives the same pixels") {
  auto r = offscreen(640, 400);
  Overlay o;
  o.touches = {{1, {320, 200}}};
  r->draw(sample::open_fan(640, 400, 12, 4, 120, 3), &o);
  const auto path = (std::filesystem::temp_directory_path() / "fandeck-test-renderer.png").string();
  std::string error;
  REQUIRE(r->save_png(path, &error));
  SDL_Surface* loaded = IMG_Load(path.c_str());
  REQUIRE(loaded);
  SDL_Surface* argb = SDL_ConvertSurfaceFormat(loaded, SDL_PIXELFORMAT_ARGB8888, 0);
  SDL_FreeSurface(loaded);
  REQUIRE(argb);
  CHECK(same_pixels(argb, r->surface()));
  SDL_FreeSurface(argb);
  std::filesystem::remove(path);

  CHECK_FALSE(r->save_png("/nonexistent-dir/x.png", &error));
  CHECK(error.find("/nonexistent-dir/x.png") != std::string::npos);
}

TEST_CASE("renderer: the same snapshot gives the same bytes, every time") {
  const FanSnapshot f = sample::open_fan(kW, kH, 12, 6, 120, 7);
  Overlay o;
  o.touches = {{5, {410.5f, 233.25f}}};
  o.gesture = "two-finger hold";
  o.fps = 120, o.latency_ms = 4.5;
  auto a = offscreen(), b = offscreen();
  a->draw(f, &o);
  b->draw(sample::open_fan(kW, kH, 3));  // something else first, to warm caches differently
  b->draw(f, &o);
  CHECK(same_pixels(a->surface(), b->surface()));
  a->draw(f, &o);
  CHECK(same_pixels(a->surface(), b->surface()));
}

TEST_CASE("renderer: bad snapshots and overlays are drawn around, never crash") {
  auto r = offscreen();
  r->draw(FanSnapshot{});
  const Rgba corner = r->read_pixel(5, 595);

  FanSnapshot f = sample::open_fan(kW, kH, 4);
  const float nan = std::nanf(""), inf = INFINITY;
  f.blades[0].tip = {nan, 3};
  f.blades[1].width_px = -20;
  f.blades[2].pivot = {inf, -inf};
  f.blades[3].label = std::string("\xff\xfe\xc3", 3) + std::string(5000, 'x');
  f.blades.push_back(sample::blade(9, "huge", kBlue, {1e30f, -1e30f}, 0, 1e30f, 1e30f));
  f.blades.push_back(sample::blade(10, "far", kBlue, {-5e5f, 4e5f}, 45, 9e5f, 3e5f));
  BladeSnapshot deep = sample::blade(11, "deep", kBlue, {100, 100}, 10, 50, 20);
  for (int i = 0; i < 50; ++i) {
    BladeSnapshot parent = sample::blade(12 + i, "d", kOchre, {100, 100}, 10.0f + i, 50, 20);
    parent.children.push_back(std::move(deep));
    deep = std::move(parent);
  }
  f.blades.push_back(std::move(deep));
  f.cover.angle_deg = nan;
  Overlay o;
  o.touches.push_back({1, {nan, nan}});
  o.touches.push_back({2, {-1e9f, 1e9f}});
  o.touches.push_back({3, {1e30f, -1e30f}});
  for (int i = 0; i < 1000; ++i) o.touches.push_back({i, {10.0f * (i % 80), 500}});
  o.gesture = std::string(10000, 'g');
  o.fps = nan, o.latency_ms = inf;
  r->draw(f, &o);
  (void)r->read_pixel(-1, -1);
  CHECK(r->read_pixel(-1, 5) == Rgba{});
  CHECK(r->read_pixel(kW, 5) == Rgba{});
  r->draw(FanSnapshot{});
  CHECK(r->read_pixel(5, 595) == corner);
}

TEST_CASE("renderer: offscreen resize and unusable sizes") {
  auto r = offscreen(320, 200);
  CHECK(r->width() == 320);
  REQUIRE(r->resize(1024, 576));
  r->draw(sample::open_fan(1024, 576));
  CHECK(r->width() == 1024);
  CHECK(r->height() == 576);
  CHECK(r->read_pixel(1023, 575).a == 255);
  CHECK_FALSE(r->resize(0, 100));
  CHECK_FALSE(r->resize(100000, 100));
  CHECK(r->width() == 1024);

  RendererOptions o;
  o.width = -3;
  std::string error;
  CHECK_FALSE(Renderer::create(o, &error));
  CHECK_FALSE(error.empty());
  CHECK(r->window() == nullptr);
  CHECK(r->window_id() == 0);
  CHECK(r->present());
  CHECK(r->pixel_density() == 1.0f);
}

TEST_CASE("renderer: the font can be overridden, and a bad override is an error") {
  RendererOptions o;
  o.width = 100, o.height = 100;
  o.font_path = "/nonexistent/font.ttf";
  std::string error;
  CHECK_FALSE(Renderer::create(o, &error));
  CHECK(error.find("/nonexistent/font.ttf") != std::string::npos);

  auto r = offscreen(100, 100);
  if (r->font_path().empty()) FAIL("no DejaVuSans.ttf found: install fonts-dejavu-core");
  o.font_path = r->font_path();
  auto again = Renderer::create(o, &error);
  REQUIRE(again);
  CHECK(again->font_path() == o.font_path);
}

TEST_CASE("renderer: a window under SDL's offscreen video driver shows the offscreen pixels") {
  ::setenv("SDL_VIDEODRIVER", "offscreen", 1);
  RendererOptions o;
  o.target = Target::window;
  o.width = 640, o.height = 400;
  o.software = true;  // no GPU here
  std::string error;
  auto w = Renderer::create(o, &error);
  INFO(error);
  REQUIRE(w);
  CHECK(w->window() != nullptr);
  CHECK(w->window_id() != 0);
  REQUIRE(w->width() == 640);
  REQUIRE(w->height() == 400);
  CHECK(w->pixel_density() == 1.0f);
  const FanSnapshot f = sample::open_fan(640, 400, 12, 4, 120, 3);
  w->draw(f);
  CHECK(w->present());
  CHECK_FALSE(w->update_output_size());  // nothing changed

  auto off = offscreen(640, 400);
  off->draw(f);
  CHECK(same_pixels(w->surface(), off->surface()));
}

TEST_CASE("renderer: full screen takes the display's size") {
  ::setenv("SDL_VIDEODRIVER", "offscreen", 1);
  RendererOptions o;
  o.target = Target::fullscreen;
  o.software = true;
  std::string error;
  auto w = Renderer::create(o, &error);
  INFO(error);
  REQUIRE(w);
  SDL_DisplayMode mode;
  REQUIRE(SDL_GetDesktopDisplayMode(0, &mode) == 0);
  CHECK(w->width() == mode.w);
  CHECK(w->height() == mode.h);
  CHECK_FALSE(w->resize(640, 400));  // the display decides
  w->draw(sample::open_fan(w->width(), w->height()));
  CHECK(w->present());
}

TEST_CASE("renderer: offscreen needs no video driver at all; a window without one is an error") {
  ::setenv("SDL_VIDEODRIVER", "no-such-driver", 1);
  auto r = offscreen(320, 200);
  r->draw(sample::open_fan(320, 200));
  CHECK(r->read_pixel(160, 100).a == 255);

  RendererOptions o;
  o.target = Target::window;
  o.software = true;
  std::string error;
  CHECK_FALSE(Renderer::create(o, &error));
  CHECK(error.find("SDL video") != std::string::npos);
}

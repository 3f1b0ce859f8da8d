// Hand-built fan snapshots for the renderer's tests and bench-render.
#pragma once

#include <cmath>
#include <string>

#include "physics/fan_snapshot.h"

namespace fandeck::sample {

inline BladeSnapshot blade(int id, std::string label, std::array<std::uint8_t, 3> rgb, glm::vec2 pivot,
                           float angle_deg, float length, float width) {
  BladeSnapshot b;
  b.id = id;
  b.label = std::move(label);
  b.rgb = rgb;
  b.pivot = pivot;
  b.angle_deg = angle_deg;
  const float a = angle_deg * 3.14159265f / 180.0f;
  b.tip = pivot + glm::vec2{std::cos(a), std::sin(a)} * length;
  b.width_px = width;
  return b;
}

struct Paint {
  const char* name;
  std::array<std::uint8_t, 3> rgb;
};

// A demo catalogue of paint colours, one per category blade.
inline constexpr Paint kPaints[12] = {
    {"Pompeian Red", {0xa8, 0x2c, 0x2a}}, {"Terracotta", {0xc4, 0x62, 0x3f}},
    {"Saffron", {0xe8, 0x9a, 0x2b}},      {"Mustard Seed", {0xd8, 0xb8, 0x3c}},
    {"Sage Green", {0x9c, 0xaf, 0x88}},   {"Forest Floor", {0x3f, 0x6b, 0x48}},
    {"Teal Lagoon", {0x2f, 0x86, 0x85}},  {"Harbour Blue", {0x3a, 0x64, 0x9a}},
    {"Indigo Night", {0x2c, 0x2f, 0x5e}}, {"Lavender Mist", {0xb4, 0xa7, 0xd0}},
    {"Rose Quartz", {0xe6, 0xb4, 0xb8}},  {"Linen White", {0xf0, 0xea, 0xdc}}};

inline std::array<std::uint8_t, 3> shade(std::array<std::uint8_t, 3> c, float t) {  // t<0 darker, >0 lighter
  std::array<std::uint8_t, 3> out{};
  for (int i = 0; i < 3; ++i) {
    const float v = t < 0 ? c[i] * (1 + t) : c[i] + (255 - c[i]) * t;
    out[i] = static_cast<std::uint8_t>(std::lround(v));
  }
  return out;
}

// An open fan: `blades` category blades fanned over `spread_deg` about a pivot
// near the bottom centre of a w x h screen, each with `children` sub-blades;
// the blade `expanded` (-1: none, kAllBloomed: every blade) has its children
// bloomed around it; the others' children lie hidden beneath them.
// The cover lies on top, just past the last blade.
inline constexpr int kAllBloomed = -2;

inline FanSnapshot open_fan(int w, int h, int blades = 12, int children = 0, float spread_deg = 120,
                            int expanded = -1) {
  FanSnapshot fan;
  fan.t_ms = 1000;
  fan.open = 1;
  const glm::vec2 pivot{w * 0.5f, h * 0.86f};
  const float length = h * 0.70f, width = h * 0.085f;
  const float first = -90 - spread_deg / 2;
  for (int i = 0; i < blades; ++i) {
    const Paint& p = kPaints[i % 12];
    const float a = blades > 1 ? first + spread_deg * i / (blades - 1) : -90;
    BladeSnapshot b = blade(i, p.name, p.rgb, pivot, a, length, width);
    for (int k = 0; k < children; ++k) {
      const float t = children > 1 ? static_cast<float>(k) / (children - 1) : 0.5f;
      const bool bloomed = i == expanded || expanded == kAllBloomed;
      const float ca = bloomed ? a - 16 + 32 * t : a;
      BladeSnapshot c = blade(100 * (i + 1) + k, std::string(p.name) + " " + std::to_string(k + 1),
                              shade(p.rgb, -0.45f + 0.9f * t), pivot, ca, length * 0.92f, width * 0.8f);
      b.children.push_back(std::move(c));
    }
    b.expanded = i == expanded || expanded == kAllBloomed;
    fan.blades.push_back(std::move(b));
  }
  fan.cover = blade(-1, "fandeck", {0x3b, 0x4a, 0x6b}, pivot, first + spread_deg + 9, length, width * 1.05f);
  return fan;
}

// `b` and its children turned by `deg` (clockwise on screen) about `about`.
inline void turn(BladeSnapshot& b, glm::vec2 about, float deg) {
  const float a = deg * 3.14159265f / 180.0f, c = std::cos(a), s = std::sin(a);
  auto rotate = [&](glm::vec2 p) {
    const glm::vec2 d = p - about;
    return about + glm::vec2{c * d.x - s * d.y, s * d.x + c * d.y};
  };
  b.pivot = rotate(b.pivot), b.tip = rotate(b.tip), b.angle_deg += deg;
  for (BladeSnapshot& k : b.children) turn(k, about, deg);
}

// The whole fan turned about its cover's pivot: every shape moves, as when
// a visitor turns the fan (the worst case for a partial repaint).
inline FanSnapshot turned(FanSnapshot fan, float deg) {
  const glm::vec2 about = fan.cover.pivot;
  for (BladeSnapshot& b : fan.blades) turn(b, about, deg);
  turn(fan.cover, about, deg);
  return fan;
}

}  // namespace fandeck::sample

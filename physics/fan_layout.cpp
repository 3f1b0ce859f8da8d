// Fan: geometry. Parts and their particles, the slot a blade docks into,
// the grid's cells, what is drawn on top (and so hit first), the snapshot.
#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "physics/angle.h"
#include "physics/fan_carry.h"
#include "physics/fan.h"

namespace fandeck {

namespace {
float rad(float deg) { return deg * kPi / 180; }
}  // namespace

// Folded, a sub-blade's tip meets its blade's tip (2 px inside): no tab shows.
float Fan::sub_hinge() const {
  const float L = params_.blade_length;
  const float flush = L > 0 ? (L - params_.sub_length - 2) / L : 0;
  return std::clamp(params_.sub_hinge, 0.0f, std::max(flush, 0.0f));
}

std::array<float, 2> Fan::folded_at() const {
  return {sub_hinge(), sub_hinge() + params_.sub_length / params_.blade_length};
}

std::array<int, 2> Fan::particles(Part part) const {
  const int n = blade_count();
  if (part.kind == Part::Kind::cover) return {ring_, cover_tip_};
  if (part.blade < 0 || part.blade >= n) return {-1, -1};
  const Blade& b = blades_[part.blade];
  if (part.kind == Part::Kind::blade) return {b.pivot, b.tip};
  if (part.kind != Part::Kind::sub_blade || part.sub < 0 || part.sub >= static_cast<int>(b.sub_body.size()))
    return {-1, -1};
  const int q = world_.body(b.sub_body[part.sub]).first;
  return {q, q + 1};
}

float Fan::angle(Part part) const {
  const auto [p, q] = particles(part);
  return p < 0 ? 0.0f : direction_angle(world_.x(q) - world_.x(p));
}

// Bottom to top: attached blades in order, then bloomed families (their
// sub-blades must show: a family's fan lies over the blades after it), the
// latest bloom on top (no family bloomed before hides the one just tapped),
// the cover, and loose blades above everything.
std::vector<int> Fan::draw_order() const {
  std::vector<int> o;
  const int n = blade_count();
  auto bloomed = [&](int i) { return world_.scalar(blades_[i].bloom) > 0.01f; };
  for (int i = 0; i < n; ++i)
    if (seated(i) && !bloomed(i)) o.push_back(i);
  const auto families = static_cast<std::ptrdiff_t>(o.size());
  for (int i = 0; i < n; ++i)
    if (seated(i) && bloomed(i)) o.push_back(i);
  std::stable_sort(o.begin() + families, o.end(),
                   [&](int a, int b) { return blades_[a].bloomed_at < blades_[b].bloomed_at; });
  o.push_back(-1);
  for (int i = 0; i < n; ++i)
    if (!seated(i)) o.push_back(i);
  return o;
}

// The topmost drawn part whose (tapered) outline holds the point; failing
// that, the part whose centre line is nearest within its full width.
Part Fan::hit_test(glm::vec2 at) const {
  if (!finite(at)) return {};
  Part nearest;
  float best_d = 1e30f;
  auto hit = [&](Part part, float width) {
    const auto [p, q] = particles(part);
    float t;
    const float d = segment_distance(at, world_.x(p), world_.x(q), &t);
    if (!(t > 0 && t < 1) || d > 0.5f * width) return false;
    if (d < best_d) nearest = part, best_d = d;
    return d <= 0.5f * width * (0.34f + 0.66f * t);  // the drawn taper
  };
  const std::vector<int> order = draw_order();
  Part top;
  for (auto it = order.rbegin(); it != order.rend() && top.kind == Part::Kind::none; ++it) {
    if (*it < 0) {
      if (hit({Part::Kind::cover}, params_.blade_width)) top = {Part::Kind::cover};
      continue;
    }
    const int i = *it;
    if (hit({Part::Kind::blade, i}, params_.blade_width)) top = {Part::Kind::blade, i};
    if (world_.scalar(blades_[i].bloom) >= 0.5f)
      for (int j = static_cast<int>(blades_[i].sub_body.size()) - 1; j >= 0 && top.kind == Part::Kind::none; --j)
        if (hit({Part::Kind::sub_blade, i, j}, params_.sub_width)) top = {Part::Kind::sub_blade, i, j};
  }
  return top.kind != Part::Kind::none ? top : nearest;
}

// The slot between the attached neighbours (after the last one at the end).
float Fan::slot_angle(int i) const {
  float before = angle({Part::Kind::cover});
  for (int k = i - 1; k >= 0; --k)
    if (seated(k)) {
      before = angle({Part::Kind::blade, k});
      break;
    }
  for (int k = i + 1; k < blade_count(); ++k)
    if (seated(k)) return before + 0.5f * wrapped_difference(angle({Part::Kind::blade, k}), before);
  return before + rad(params_.open_deg) * std::max(open(), 0.3f);
}

// The grid fills the screen: as many columns as keep every blade inside
// its cell with room to spare, blades level (labels read left to right)
// where they fit, upright otherwise; a short last row is centred.
Pose Fan::cell(int i) const {
  const int n = std::max(blade_count(), 1);
  const float L = params_.blade_length, w = params_.blade_width, g = params_.grid_gap;
  int best_cols = 1;
  bool best_level = true;
  float best = -1;
  for (bool level : {true, false})
    for (int cols = 1; cols <= n; ++cols) {
      const int rows = (n + cols - 1) / cols;
      const float cw = size_.x / cols, ch = size_.y / rows;
      const float fit = level ? std::min(cw / (L + g), ch / (w + g)) : std::min(cw / (w + g), ch / (L + g));
      if (fit > best + 1e-4f && !(best >= 1 && best_level && !level)) best = fit, best_cols = cols, best_level = level;
    }
  const int cols = best_cols, rows = (n + cols - 1) / cols, row = i / cols, col = i % cols;
  const int in_row = row == rows - 1 ? n - row * cols : cols;
  const float cw = size_.x / cols, ch = size_.y / rows;
  const float x0 = (col + 0.5f * (cols - in_row)) * cw, y0 = row * ch;
  if (best_level) return {{x0 + 0.5f * (cw - L), y0 + 0.5f * ch}, 0};
  return {{x0 + 0.5f * cw, y0 + 0.5f * (ch + L)}, -0.5f * kPi};
}

// The grid pulls every particle of a family (folded, to its place in the
// cell) by its own mass: a pull on the blade alone dragged its eight
// sub-blades as well, five times the mass it was tuned for, and the
// strongest slider overshot the cell by 25 px. It turns the blade to the
// cell's angle about its centre: pulled by its ends alone, a blade pointing
// away from its cell (re-oriented, level the other way) slid there as a
// stuck rod, then flipped.
void Fan::declare_grid(int i, Stiffness grid) {
  Blade& b = blades_[i];
  for (int k = 0; k < 2; ++k) b.hold[k] = world_.add(PointGoal{.p = b.pivot + k}, grid, rule(Rule::grid));
  b.level = world_.add(AngleRange{.p = b.pivot, .q = b.tip}, grid, rule(Rule::grid));  // from the x axis
  for (int sb : b.sub_body)
    for (int k = 0; k < 2; ++k)
      b.sub_hold.push_back(world_.add(PointGoal{.p = world_.body(sb).first + k}, grid, rule(Rule::grid)));
}

// The screen's edge holds loose blades in (half a blade's width inside); in
// the grid, each blade is pulled to its cell, its sub-blades folded on it
// (setting a goal wakes its particle: asleep, a sub-blade is immovable and
// its hinge would hold the blade in its old cell).
void Fan::place_cells() {
  const float m = 0.5f * params_.blade_width;
  const glm::vec2 lo{m, m}, hi = glm::max(size_ - m, lo);
  for (int i = 0; i < blade_count(); ++i) {
    Blade& b = blades_[i];
    for (int k = 0; k < 2; ++k) {
      Bounds& e = world_.get<Bounds>(b.edge[k]);
      e.lo = lo, e.hi = hi;
    }
    if (!grid_) continue;
    const Pose at = cell(i), fold{at.position + sub_hinge() * params_.blade_length * unit_at(at.angle), at.angle};
    for (int k = 0; k < 2; ++k) world_.get<PointGoal>(b.hold[k]).goal = world_.posed(b.body, k, at);
    aim(b.level, at.angle);
    for (std::size_t j = 0; j < b.sub_hold.size(); ++j)
      world_.get<PointGoal>(b.sub_hold[j]).goal = world_.posed(b.sub_body[j / 2], static_cast<int>(j % 2), fold);
  }
}

FanSnapshot Fan::snapshot() const {
  FanSnapshot s{world_.time() * 1000, open(), locked(), grid_, {}, {}, draw_order(), {}};
  auto fill = [&](BladeSnapshot& o, int id, const std::string& label, Rgb rgb, Part part, float width) {
    const auto [p, q] = particles(part);
    o.id = id, o.label = label, o.rgb = rgb, o.width_px = width;
    o.pivot = world_.x(p), o.tip = world_.x(q);
    o.angle_deg = angle(part) * 180 / kPi;
  };
  fill(s.cover, -1, cat_.title, {250, 248, 240}, {Part::Kind::cover}, params_.blade_width);
  const int n = blade_count();
  for (int i = 0; i < n; ++i) {
    const Category& c = cat_.categories[i];
    BladeSnapshot& o = s.blades.emplace_back();
    fill(o, i, c.label, c.rgb, {Part::Kind::blade, i}, params_.blade_width);
    o.attached = attached(i);
    o.expanded = expanded(i);
    for (int j = 0; j < static_cast<int>(c.subs.size()); ++j)
      fill(o.children.emplace_back(), n + i * static_cast<int>(c.subs.size()) + j, c.subs[j].label,
           c.subs[j].rgb, {Part::Kind::sub_blade, i, j}, params_.sub_width);
  }
  Carry::snapshot(*this, s);
  return s;
}

// Where each blade comes back to from the grid, from the cover: an attached
// blade where it is, a loose one between its attached neighbours (it was
// torn off, and its last angle may lie anywhere): all in order, so that
// landing seats none out of it. One that landed out of order met the
// rigid ordering 80 degrees off, was swung back in one sweep and threw
// the fan about at the speed cap (bench-soak --seed 6).
void Fan::capture_grid_rel(float cover) {
  const int n = blade_count();
  const float gap = rad(params_.min_deg);
  auto rel = [&](int i) {
    const float a = wrapped_difference(angle({Part::Kind::blade, i}), cover);
    return a < 0 ? a + kTwoPi : a;
  };
  for (int i = 0; i < n; ++i) {
    if (attached(i)) {
      blades_[i].grid_rel = rel(i);
      continue;
    }
    int lo = i - 1, hi = i + 1;
    while (lo >= 0 && !attached(lo)) --lo;
    while (hi < n && !attached(hi)) ++hi;
    const float from = lo >= 0 ? rel(lo) : 0.0f, to = hi < n ? rel(hi) : kTwoPi - gap;
    const int k = i - lo, slots = hi - lo;  // the loose ones share the room evenly
    blades_[i].grid_rel = from + (to - from) * static_cast<float>(k) / static_cast<float>(slots);
  }
}

}  // namespace fandeck

#include "bench/soak/soak.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "daemon/config.h"
#include "daemon/settings.h"

namespace fandeck::soak {

namespace {

using wall = std::chrono::steady_clock;
double us_since(wall::time_point t0) { return std::chrono::duration<double, std::micro>(wall::now() - t0).count(); }

constexpr std::int64_t loop_tick_us = 16'667;     // `fandeck run` draws at 60 Hz while the fan moves
constexpr std::int64_t settle_limit_us = 60'000'000;

Part cover() { return {Part::Kind::cover, -1, -1}; }
Part blade(int i) { return {Part::Kind::blade, i, -1}; }

glm::vec2 rotate(glm::vec2 v, float rad) {
  return {v.x * std::cos(rad) - v.y * std::sin(rad), v.x * std::sin(rad) + v.y * std::cos(rad)};
}

long rss_kb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  long pages = 0, resident = 0;
  if (f && std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
  if (f) std::fclose(f);
  return resident * 4;
}

}  // namespace

Soak::Soak(const SoakOptions& options)
    : options_(options), table_(table_options(default_config(), options.width, options.height)), rng_(options.seed) {
  if (options_.draw_every > 0) {
    RendererOptions ro;
    ro.backend = Backend::cpu;
    ro.target = Target::offscreen;
    ro.width = options_.width;
    ro.height = options_.height;
    renderer_ = Renderer::create(ro);
    if (renderer_) renderer_->draw(table_.snapshot());  // fonts and caches in before the day starts
  }
  table_.on_gesture = [this](const Gesture&) { ++result_.gestures; };
  table_.advance_to(0);
}

SoakResult Soak::run() {
  const auto end_us = static_cast<std::int64_t>(options_.hours * 3600e6);
  while (t_us_ < end_us) {
    visit();
    // Minutes to hours until the next visitor, log-uniform.
    const auto gap = static_cast<std::int64_t>(std::exp(uniform(std::log(60.0), std::log(3 * 3600.0))) * 1e6);
    settle(std::min(gap, std::max<std::int64_t>(0, end_us - t_us_)));
  }
  result_.simulated_h = static_cast<double>(t_us_) / 3600e6;
  result_.nan_repairs += table_.fan().world().repairs();
  result_.fan_at_rest_at_end = table_.at_rest() && table_.fan().at_rest();
  return result_;
}

void Soak::visit() {
  ++result_.visits;
  frame_us_ = 1'000'000 / pick(60, 250);
  for (int n = pick(4, 24); n > 0; --n) {
    act();
    during(pick(200, 4000));  // a pause, no finger down
  }
}

void Soak::act() {
  const int roll = pick(0, 99);
  if (roll < 15) {
    tap(on(cover(), 0.7f), pick(40, 150));
  } else if (roll < 30) {
    tap(on(random_part(), 0.9f), pick(40, 150));
  } else if (roll < 38) {  // a double tap: re-orient to the blade
    const glm::vec2 p = on(blade(pick(0, table_.fan().blade_count() - 1)), 0.85f);
    tap(p, 60);
    during(80);
    tap(p, 60);
  } else if (roll < 58) {  // leafing, or a flick
    const bool flick = roll >= 50;
    const glm::vec2 by = rotate({static_cast<float>(uniform(flick ? 150 : 30, flick ? 450 : 250)), 0},
                                static_cast<float>(uniform(0, 6.2832)));
    drag(roll < 53 ? cover() : random_part(), static_cast<float>(uniform(0.5, 0.95)), by, flick ? pick(60, 160) : pick(300, 1500),
         flick);
  } else if (roll < 66) {
    lock_and_move();
  } else if (roll < 72) {
    tear_off_and_flick_back();
  } else if (roll < 76) {  // a long press on the cover: grid on or off
    tap(on(cover(), 0.65f), pick(850, 1200));
  } else {
    crowd();
  }
}

void Soak::tap(glm::vec2 p, int ms) {
  const int id = next_id_++;
  fingers_[id] = p;
  during(ms);
  fingers_.erase(id);
  during(20);
}

void Soak::drag(Part part, float along, glm::vec2 by, int ms, bool flick) {
  const glm::vec2 p = on(part, along);
  const int id = next_id_++;
  fingers_[id] = p;
  during(40);
  during(ms, [&](double u) { fingers_[id] = clamp_to_screen(p + static_cast<float>(u) * by); });
  if (!flick) during(pick(50, 300));
  fingers_.erase(id);
  during(20);
}

void Soak::lock_and_move() {
  const glm::vec2 a = on(cover(), 0.45f), b = on(cover(), 0.8f), c = 0.5f * (a + b);
  const int ia = next_id_++, ib = next_id_++;
  fingers_[ia] = a;
  fingers_[ib] = b;
  during(pick(250, 500));
  const glm::vec2 shift{static_cast<float>(uniform(-200, 200)), static_cast<float>(uniform(-150, 150))};
  const auto turn = static_cast<float>(uniform(-0.5, 0.5));
  during(pick(400, 1500), [&](double u) {
    const auto k = static_cast<float>(u);
    fingers_[ia] = clamp_to_screen(c + k * shift + rotate(a - c, k * turn));
    fingers_[ib] = clamp_to_screen(c + k * shift + rotate(b - c, k * turn));
  });
  fingers_.clear();
  during(20);
}

void Soak::tear_off_and_flick_back() {
  const int hold = next_id_++;
  fingers_[hold] = on(cover(), 0.6f);
  during(150);
  const int i = pick(0, table_.fan().blade_count() - 1);
  FanSnapshot s = table_.snapshot();
  const BladeSnapshot& b = s.blades[static_cast<std::size_t>(i)];
  const glm::vec2 p = on(blade(i), 0.9f);
  const glm::vec2 out = glm::length(b.tip - b.pivot) > 1 ? glm::normalize(b.tip - b.pivot) * 300.0f : glm::vec2{0, -300};
  const int id = next_id_++;
  fingers_[id] = p;
  during(500, [&](double u) { fingers_[id] = clamp_to_screen(p + static_cast<float>(u) * out); });
  fingers_.erase(id);
  during(150);
  fingers_.erase(hold);
  during(pick(300, 1500));
  // Flick it back toward the ring (a lucky shot docks it), or leave it lying.
  if (pick(0, 3) == 0) return;
  s = table_.snapshot();
  const BladeSnapshot& t = s.blades[static_cast<std::size_t>(i)];
  const glm::vec2 grab = 0.5f * (t.pivot + t.tip), to = s.cover.pivot - grab;
  if (!on_screen(grab)) return;  // it lies off the glass, out of reach
  const glm::vec2 dir = glm::length(to) > 1 ? glm::normalize(to) : glm::vec2{1, 0};
  const int fl = next_id_++;
  fingers_[fl] = grab;
  during(40);
  during(110, [&](double u) { fingers_[fl] = clamp_to_screen(grab + static_cast<float>(u) * 150.0f * dir); });
  fingers_.erase(fl);
  during(20);
}

void Soak::crowd() {
  // One to ten fingers anywhere, wandering: children at the table.
  const int n = pick(1, 10);
  std::map<int, std::pair<glm::vec2, glm::vec2>> paths;  // id -> start, velocity (px/s)
  for (int k = 0; k < n; ++k)
    paths[next_id_++] = {{static_cast<float>(uniform(0, options_.width)), static_cast<float>(uniform(0, options_.height))},
                         {static_cast<float>(uniform(-600, 600)), static_cast<float>(uniform(-600, 600))}};
  const int ms = pick(200, 3000);
  during(ms, [&](double u) {
    for (auto it = paths.begin(); it != paths.end();) {  // a finger that slides off the glass is lifted
      const glm::vec2 p = it->second.first + static_cast<float>(u * ms / 1000.0) * it->second.second;
      if (on_screen(p)) {
        fingers_[it->first] = p;
        ++it;
      } else {
        fingers_.erase(it->first);
        it = paths.erase(it);
      }
    }
  });
  fingers_.clear();
  during(20);
}

void Soak::during(int ms, const std::function<void(double)>& at) {
  const std::int64_t start = t_us_, end = t_us_ + ms * 1000LL;
  while (t_us_ < end) {
    if (at) at(static_cast<double>(t_us_ - start) / static_cast<double>(end - start));
    frame();
    t_us_ += frame_us_;
  }
}

void Soak::frame() {
  // 24-inch panel: millimetres for the recogniser's thresholds.
  const double mm_per_px = 609.6 / std::hypot(options_.width, options_.height);
  auto contact = [&](int id, glm::vec2 p, ContactState state) {
    Contact c;
    c.id = id;
    c.slot = id % 10;
    c.state = state;
    c.nx = std::clamp(static_cast<double>(p.x) / options_.width, 0.0, 1.0);
    c.ny = std::clamp(static_cast<double>(p.y) / options_.height, 0.0, 1.0);
    c.x = static_cast<std::int32_t>(c.nx * options_.width);
    c.y = static_cast<std::int32_t>(c.ny * options_.height);
    c.x_mm = c.x * mm_per_px;
    c.y_mm = c.y * mm_per_px;
    return c;
  };
  TouchFrame f;
  f.t_us = t_us_;
  for (const auto& [id, p] : down_)
    if (!fingers_.count(id)) f.contacts.push_back(contact(id, p, ContactState::up));
  for (const auto& [id, p] : fingers_)
    f.contacts.push_back(contact(id, p, down_.count(id) ? ContactState::move : ContactState::down));
  down_ = fingers_;
  const auto t0 = wall::now();
  if (!f.contacts.empty()) table_.feed(f);
  table_.advance_to(t_us_);
  result_.max_frame_us = std::max(result_.max_frame_us, us_since(t0));
  if (f.contacts.empty()) return;
  if (++result_.frames % std::max(1, options_.draw_every) != 0 || options_.draw_every <= 0) return;
  const FanSnapshot s = table_.snapshot();
  if (!finite(s)) ++result_.nan_repairs;
  if (!renderer_) return;
  const auto d0 = wall::now();
  renderer_->draw(s);
  ++result_.draws;
  result_.max_draw_us = std::max(result_.max_draw_us, us_since(d0));
}

void Soak::settle(std::int64_t gap_us) {
  std::int64_t spent = 0;
  for (; !table_.at_rest() && spent < settle_limit_us; spent += loop_tick_us) {
    t_us_ += loop_tick_us;
    table_.advance_to(t_us_);
  }
  if (!table_.at_rest()) ++result_.unsettled;
  if (options_.verbose) {  // one line a visit: where the fan was left, how much it still moves
    const FanSnapshot f = table_.snapshot();
    std::fprintf(stderr, "bench-soak: %9.1f s visit %lld left the cover at (%.0f, %.0f), open %.2f, locked %d, grid %d, "
                 "kinetic energy %g, %s, rss %ld kB\n", static_cast<double>(t_us_) / 1e6, static_cast<long long>(result_.visits),
                 f.cover.pivot.x, f.cover.pivot.y, f.open, f.locked, f.grid, table_.fan().world().kinetic_energy(),
                 table_.at_rest() ? "at rest" : "still moving", rss_kb());
  }
  t_us_ += std::max<std::int64_t>(0, gap_us - spent);
  table_.advance_to(t_us_);
}

glm::vec2 Soak::on(Part part, float along) {
  // A point the fan's own hit test puts on the part, as a visitor aims, and
  // on the screen: nobody touches a blade where it hangs off the glass.
  const FanSnapshot s = table_.snapshot();
  const BladeSnapshot& b = part.kind == Part::Kind::cover ? s.cover : s.blades[static_cast<std::size_t>(part.blade)];
  for (float f : {along, along - 0.1f, along + 0.05f, along - 0.2f, along - 0.3f, 0.5f, 0.95f, 0.3f, 0.15f}) {
    const glm::vec2 p = b.pivot + f * (b.tip - b.pivot);
    if (on_screen(p) && table_.fan().hit_test(p) == part) return p;
  }
  return clamp_to_screen(b.pivot + along * (b.tip - b.pivot));  // it misses, as a visitor would
}

bool Soak::on_screen(glm::vec2 p) const {
  return p.x >= 0 && p.y >= 0 && p.x < static_cast<float>(options_.width) && p.y < static_cast<float>(options_.height);
}

glm::vec2 Soak::clamp_to_screen(glm::vec2 p) const {
  return {std::clamp(p.x, 0.0f, options_.width - 1.0f), std::clamp(p.y, 0.0f, options_.height - 1.0f)};
}

Part Soak::random_part() {
  return pick(0, 4) == 0 ? cover() : blade(pick(0, table_.fan().blade_count() - 1));
}

}  // namespace fandeck::soak

// fandeck-make-tour OUT.yml: writes the bundled demo recording.
//
// A scripted visitor tours the fan: close and open it, leaf a blade, bloom a category,
// lock the fan with two fingers and move it, fold the category, tear a blade
// off while holding the cover and flick it back (a lucky shot), then the grid
// and back. The visitor looks before touching: every touch point is taken
// from the live fan (a Table fed the very frames being recorded), so the
// recording stays right for the fan's geometry. It prints when each scene
// ends and the state it left, for the tests.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>

#include <glm/geometric.hpp>

#include "daemon/config.h"
#include "daemon/mt_decoder.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "tests/tools/touch_panel.h"

using namespace fandeck;

namespace {

constexpr int W = 1920, H = 1080;
constexpr std::int64_t frame_us = 8000;  // a 125 Hz panel

struct Visitor {
  test::TouchPanel panel{W, H, 4};
  Table table{table_options(default_config(), W, H)};
  std::unique_ptr<MtDecoder> decoder;
  std::size_t fed = 0;
  std::int64_t t = 0;
  std::map<int, glm::vec2> fingers;
  int next_id = 100;

  Visitor() { decoder = std::make_unique<MtDecoder>(panel.recording().device); }

  void tick() {
    panel.frame(t, fingers);
    auto& ev = panel.recording().events;
    for (; fed < ev.size(); ++fed)
      if (auto f = decoder->feed(ev[fed])) table.feed(*f);
    table.advance_to(t);
    t += frame_us;
  }
  // Runs for `ms`, calling `at(u)` with u from 0 to 1 before each frame.
  void during(int ms, const std::function<void(double)>& at = {}) {
    const std::int64_t start = t, end = t + ms * 1000LL;
    while (t < end) {
      if (at) at(static_cast<double>(t - start) / static_cast<double>(end - start));
      tick();
    }
  }
  int down(glm::vec2 p) {
    fingers[next_id] = p;
    return next_id++;
  }
  void up(int id) { fingers.erase(id); }

  // A point on `part` that the fan's own hit test agrees is on it.
  glm::vec2 on(Part part, float along) {
    FanSnapshot s = table.snapshot();
    const BladeSnapshot& b = part.kind == Part::Kind::cover ? s.cover : s.blades[static_cast<std::size_t>(part.blade)];
    for (float f : {along, along - 0.1f, along + 0.05f, along - 0.2f, along - 0.3f, 0.5f, 0.95f}) {
      glm::vec2 p = b.pivot + f * (b.tip - b.pivot);
      if (table.fan().hit_test(p) == part) return p;
    }
    std::fprintf(stderr, "make-tour: at %.0f ms no point of part %d/%d is on it\n", t / 1000.0,
                 static_cast<int>(part.kind), part.blade);
    return b.pivot + along * (b.tip - b.pivot);
  }
  void tap(glm::vec2 p, int ms = 90) {
    int id = down(p);
    during(ms);
    up(id);
  }
  void say(const char* scene) {
    FanSnapshot s = table.snapshot();
    int detached = 0, expanded = 0;
    for (auto& b : s.blades) {
      detached += !b.attached;
      expanded += b.expanded;
    }
    std::printf("%8.1f ms  %-32s open %.2f locked %d grid %d detached %d expanded %d cover (%.0f, %.0f) %.1f deg\n",
                t / 1000.0, scene, s.open, s.locked, s.grid, detached, expanded, s.cover.pivot.x, s.cover.pivot.y,
                s.cover.angle_deg);
  }
};

Part cover() { return {Part::Kind::cover, -1, -1}; }
Part blade(int i) { return {Part::Kind::blade, i, -1}; }

glm::vec2 rotate(glm::vec2 v, float rad) {
  return {v.x * std::cos(rad) - v.y * std::sin(rad), v.x * std::sin(rad) + v.y * std::cos(rad)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fandeck-make-tour OUT.yml\n");
    return 1;
  }
  Visitor v;
  v.during(800);
  v.say("start (the fan rests open)");

  v.tap(v.on(cover(), 0.7f));  // close
  v.during(1400);
  v.say("tapped the cover: closed");
  v.tap(v.on(cover(), 0.7f));  // open again
  v.during(1600);
  v.say("tapped the cover: open");

  {  // leaf: drag blade 7 sideways, along its arc
    const glm::vec2 a = v.on(blade(7), 0.85f);
    const glm::vec2 side = glm::normalize(rotate(a - v.table.snapshot().cover.pivot, 1.5708f)) * 140.0f;
    const int id = v.down(a);
    v.during(700, [&](double u) { v.fingers[id] = a + static_cast<float>(u) * side; });
    v.during(150);
    v.up(id);
    v.during(1200);
    v.say("leafed blade 7");
  }

  v.tap(v.on(blade(3), 0.9f));  // bloom, once the double-tap window closes
  v.during(1800);
  v.say("tapped blade 3: bloom");

  {  // lock with two fingers on the cover, then move and turn the fan
    const glm::vec2 a = v.on(cover(), 0.45f), b = v.on(cover(), 0.8f);
    const glm::vec2 c = 0.5f * (a + b);
    const int ia = v.down(a), ib = v.down(b);
    v.during(300);
    v.say("two fingers on the cover");
    const glm::vec2 shift{150, -50};
    const float turn = 0.21f;  // 12 degrees
    v.during(1200, [&](double u) {
      const float k = static_cast<float>(u);
      v.fingers[ia] = c + k * shift + rotate(a - c, k * turn);
      v.fingers[ib] = c + k * shift + rotate(b - c, k * turn);
    });
    v.during(200);
    v.say("moved and turned the locked fan");
    v.up(ia);
    v.up(ib);
    v.during(1400);
    v.say("let go");
  }

  v.tap(v.on(blade(3), 0.9f));  // fold
  v.during(1200);
  v.say("tapped blade 3: fold");

  {  // tear blade 9 off while holding the cover
    const int hold = v.down(v.on(cover(), 0.6f));
    v.during(150);
    FanSnapshot s = v.table.snapshot();
    const glm::vec2 p = v.on(blade(9), 0.9f);
    const glm::vec2 out = glm::normalize(s.blades[9].tip - s.blades[9].pivot) * 300.0f;
    const int id = v.down(p);
    v.during(500, [&](double u) { v.fingers[id] = p + static_cast<float>(u) * out; });
    v.during(100);
    v.up(id);
    v.during(150);
    v.up(hold);
    v.during(900);
    v.say("pulled blade 9 off the ring");

    // Flick it back toward the ring: the lucky shot docks it.
    s = v.table.snapshot();
    const BladeSnapshot& b = s.blades[9];
    const glm::vec2 grab = 0.5f * (b.pivot + b.tip);
    const glm::vec2 dir = glm::normalize(s.cover.pivot - grab);
    const int fl = v.down(grab);
    v.during(40);
    v.during(110, [&](double u) { v.fingers[fl] = grab + static_cast<float>(u) * 150.0f * dir; });
    v.up(fl);
    v.during(2000);
    v.say("flicked blade 9 back");
  }

  {  // the grid and back: long presses on the cover
    int id = v.down(v.on(cover(), 0.7f));
    v.during(900);
    v.up(id);
    v.during(2500);
    v.say("long press: grid");
    id = v.down(v.on(cover(), 0.6f));
    v.during(900);
    v.up(id);
    v.during(2500);
    v.say("long press: back to the fan");
  }
  v.panel.idle_until(v.t + 500'000);

  std::ofstream out(argv[1]);
  write_libinput_record(v.panel.recording(), out);
  return out ? 0 : 1;
}

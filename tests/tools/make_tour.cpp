// fandeck-make-tour TOUR.yml SCENE0.yml [PICTURE.png]: writes the bundled
// demo recordings (and the README picture: the grouped fan, bloomed, drawn
// by the CPU reference renderer at the end of scene 2's leafing).
//
// SCENE0.yml is the paper's scene 0, for a fan with magic off: blades
// leafed across each other, a tap and a drag on the cover. TOUR.yml is
// scenes 1 to 5 with magic on: tap and cover-drag open, leaf and group
// blades, bloom a category and leaf its sub-blades, lock with two fingers
// and move keeping the grouping, re-orient by a double tap, tear a blade off
// with the cover held, re-attach it by hand and by a lucky-shot toss, the
// grid and back, and last a bloom of the grouped fan.
// `fandeck demo` replays SCENE0 with `[fan] magic = false`, then TOUR.
//
// It prints when each scene ends and the state it left, for a person; the
// tests read the states back from `fandeck replay --trace-states`.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "renderer/renderer.h"

#include "tests/tools/tour_visitor.h"

using namespace fandeck;
using namespace fandeck::test;

namespace {

glm::vec2 ring(Visitor& v) { return v.look().cover.pivot; }

// Scene 0, magic off: the blades turn freely but nothing helps.
void scene0(Visitor& v) {
  v.during(800);
  v.say("scene 0: magic off, the fan rests");
  v.arc(v.on(blade(6), 0.85f), ring(v), 0.7f, 1000, 100);  // leaf blade 6 across its neighbours
  v.during(1200);
  v.say("leafed blade 6 past its neighbours");
  v.tap(v.on(cover(), 0.7f));  // no spring-loaded open or close
  v.during(1000);
  v.say("tapped the cover");
  const glm::vec2 c = v.on(cover(), 0.7f);
  const int id = v.down(c);  // an ordinary spring: the cover lags the finger
  v.during(700, [&](float u) { v.fingers[id] = c + u * glm::vec2{0, -120}; });
  v.up(id);
  v.during(1500);
  v.say("dragged the cover");
}

// Scene 1: a tap on the cover closes and opens the fan; so does a drag of
// the cover away from the first blade.
void scene1(Visitor& v) {
  v.during(800);
  v.say("scene 1: the fan rests open");
  v.tap(v.on(cover(), 0.7f));
  v.during(1400);
  v.say("tapped the cover: closed");
  v.tap(v.on(cover(), 0.7f));
  v.during(1600);
  v.say("tapped the cover: open");
  v.tap(v.on(cover(), 0.7f));
  v.during(1400);
  v.say("tapped the cover: closed");
  // Counter-clockwise: away from the first blade, which stays stacked.
  v.arc(v.on(cover(), 0.8f), ring(v), -0.35f, 900, 200);
  v.during(1400);
  v.say("dragged the cover: open");
}


void take_picture(Visitor& v, const std::string& path) {
  RendererOptions o;
  o.width = Visitor::W;
  o.height = Visitor::H;
  std::string why;
  auto renderer = Renderer::create(o, &why);
  if (renderer) renderer->draw(v.look());
  if (!renderer || !renderer->save_png(path, &why)) std::fprintf(stderr, "make-tour: %s: %s\n", path.c_str(), why.c_str());
}

// Scene 2: leaf two blades into a grouping, bloom a category and leaf one of
// its sub-blades; then hold the cover with two fingers and move and turn the
// locked fan: the grouping goes with it.
void scene2(Visitor& v, const std::string& picture) {
  v.arc(v.on(blade(7), 0.85f), ring(v), 0.09f, 600);   // 5 degrees toward blade 8
  v.during(900);
  v.arc(v.on(blade(4), 0.85f), ring(v), -0.09f, 600);  // and blade 4 toward blade 3
  v.during(1200);
  v.say("scene 2: leafed blades 7 and 4");
  v.tap(v.on(blade(2), 0.9f));  // bloom, once the double-tap window closes
  v.during(1800);
  v.say("tapped blade 2: bloom");
  v.arc(v.on(sub_blade(2, 5), 0.85f), ring(v), 0.07f, 500);
  v.during(1200);
  v.say("leafed sub-blade 2/5");
  if (!picture.empty()) take_picture(v, picture);

  const glm::vec2 a = v.on(cover(), 0.45f), b = v.on(cover(), 0.8f), c = 0.5f * (a + b);
  const int ia = v.down(a), ib = v.down(b);
  v.during(300);
  v.say("two fingers on the cover: locked");
  const glm::vec2 shift{160, -60};
  const float turn = 0.21f;  // 12 degrees
  v.during(1400, [&](float u) {
    v.fingers[ia] = c + u * shift + rotate(a - c, u * turn);
    v.fingers[ib] = c + u * shift + rotate(b - c, u * turn);
  });
  v.during(400);
  v.say("moved and turned the locked fan");
  v.up(ia);
  v.up(ib);
  v.during(1400);
  v.say("let go");
}

// Scene 3: a double tap on a blade turns the fan to present it.
void scene3(Visitor& v) {
  const glm::vec2 p = v.on(blade(9), 0.9f);
  v.tap(p, 70);
  v.during(120);
  v.tap(p, 70);
  v.during(2500);
  v.say("scene 3: double-tapped blade 9");
  v.tap(v.on(blade(2), 0.9f));  // fold the bloom
  v.during(1500);
  v.say("tapped blade 2: fold");
}

// Scene 4: tear blade 10 off while a finger holds the cover (a small jerk),
// bring it back by hand, tear it off again and toss it back (a lucky shot).
// Prints how far the rivet and the cover moved: at the peak, and where the
// fan came to rest (the paper's small jerk: the rivet at most 30 px).
void tear_off(Visitor& v, int b) {
  const FanSnapshot s0 = v.look();
  float peak = 0, turn = 0;
  auto watch = [&](float) {
    const FanSnapshot s = v.look();
    peak = std::max(peak, glm::length(s.cover.pivot - s0.cover.pivot));
    turn = std::max(turn, std::abs(std::remainder(s.cover.angle_deg - s0.cover.angle_deg, 360.0f)));
  };
  const int hold = v.down(v.on(cover(), 0.6f));
  v.during(150, watch);
  const FanSnapshot s = v.look();
  const glm::vec2 p = v.on(blade(b), 0.9f);
  const glm::vec2 out = glm::normalize(s.blades[b].tip - s.blades[b].pivot) * 260.0f;
  const int id = v.down(p);
  v.during(500, [&](float u) {
    v.fingers[id] = p + u * out;
    watch(u);
  });
  v.during(100, watch);
  v.up(id);
  v.during(150, watch);
  v.up(hold);
  v.during(900, watch);
  const FanSnapshot s1 = v.look();
  std::printf("          tear-off of blade %d: rivet %.1f px at the peak, %.1f px at the end; cover turned %.1f deg at most, %.1f at the end\n",
              b, peak, glm::length(s1.cover.pivot - s0.cover.pivot), turn,
              std::abs(std::remainder(s1.cover.angle_deg - s0.cover.angle_deg, 360.0f)));
}

// Carries the detached blade `b`, gripped near its hinge, so the hinge
// comes onto the ring, looking at it every frame, and lets go there.
void carry_home(Visitor& v, int b) {
  const int id = v.down(v.on(blade(b), 0.2f));
  v.during(1200, [&](float) {
    const FanSnapshot s = v.look();
    const glm::vec2 miss = s.cover.pivot - s.blades[b].pivot;
    const float step = std::min(0.3f * glm::length(miss), 10.0f);  // slowing down near it
    if (step > 0.5f) v.fingers[id] += step * glm::normalize(miss);
  });
  v.during(300);
  v.up(id);
}

void scene4(Visitor& v) {
  tear_off(v, 10);
  v.say("scene 4: pulled blade 10 off the ring");
  carry_home(v, 10);
  v.during(1200);
  v.say("carried blade 10 back by hand");
  tear_off(v, 10);
  v.say("pulled blade 10 off again");
  // Toss it back toward the ring: the lucky shot docks it.
  const FanSnapshot s = v.look();
  const BladeSnapshot& b = s.blades[10];
  const glm::vec2 grab = 0.5f * (b.pivot + b.tip);
  const glm::vec2 dir = glm::normalize(s.cover.pivot - grab);
  const int id = v.down(grab);
  v.during(40);
  v.during(110, [&](float u) { v.fingers[id] = grab + u * 150.0f * dir; });
  v.up(id);
  v.during(2000);
  v.say("tossed blade 10 back: lucky shot");
}

// Scene 5: a long press on the cover flies the blades into the grid, another
// flies them back; last, the grouped fan blooms a category (the picture).
void scene5(Visitor& v) {
  int id = v.down(v.on(cover(), 0.7f));
  v.during(900);
  v.up(id);
  v.during(2500);
  v.say("scene 5: long press: grid");
  id = v.down(v.on(cover(), 0.6f));
  v.during(900);
  v.up(id);
  v.during(2500);
  v.say("long press: back to the fan");
  v.tap(v.on(blade(5), 0.9f));
  v.during(2000);
  v.say("tapped blade 5: bloom (the picture)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: fandeck-make-tour TOUR.yml SCENE0.yml [PICTURE.png]\n");
    return 1;
  }
  Config off = default_config();
  off.fan.magic = false;
  Visitor zero(off);
  scene0(zero);
  zero.panel.idle_until(zero.t + 500'000);

  Visitor v(default_config());
  scene1(v);
  scene2(v, argc == 4 ? argv[3] : "");
  scene3(v);
  scene4(v);
  scene5(v);
  v.panel.idle_until(v.t + 500'000);

  std::ofstream tour(argv[1]), first(argv[2]);
  write_libinput_record(v.panel.recording(), tour);
  write_libinput_record(zero.panel.recording(), first);
  return tour && first ? 0 : 1;
}

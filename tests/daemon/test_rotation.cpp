// [display] rotation: a panel mounted turned. The fan lives on the upright
// screen, touches are turned onto it and the picture is turned back.
#include <linux/input.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "daemon/config.h"
#include "daemon/recording.h"
#include "daemon/rotation.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "renderer/renderer.h"
#include "trace_util.h"

using namespace fandeck;
using fandeck::test::run;

namespace {

const std::string tour = std::string(FANDECK_SOURCE_DIR) + "/daemon/data/tour.yml";

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The tour's touches (authored upright on 1920x1080) as a landscape panel
// mounted in portrait reports them: the picture is turned 90 degrees
// clockwise, so an upright point (x, y) lies at the panel's (H - 1 - y, x).
Recording turned_onto_panel(Recording rec) {
  const AbsAxis ux = rec.device.abs.at(ABS_MT_POSITION_X), uy = rec.device.abs.at(ABS_MT_POSITION_Y);
  REQUIRE(ux.minimum == 0);
  REQUIRE(uy.minimum == 0);
  for (int pair : {0, 1}) {
    const int cx = pair ? ABS_MT_POSITION_X : ABS_X, cy = pair ? ABS_MT_POSITION_Y : ABS_Y;
    std::swap(rec.device.abs[cx], rec.device.abs[cy]);
  }
  for (RawEvent& e : rec.events) {
    if (e.type != EV_ABS) continue;
    if (e.code == ABS_MT_POSITION_X || e.code == ABS_X) {
      e.code = e.code == ABS_X ? ABS_Y : ABS_MT_POSITION_Y;  // upright x runs down the panel
    } else if (e.code == ABS_MT_POSITION_Y || e.code == ABS_Y) {
      e.code = e.code == ABS_Y ? ABS_X : ABS_MT_POSITION_X;  // upright y runs right to left
      e.value = uy.maximum - e.value;
    }
  }
  return rec;
}

// Every number in two state dumps within `tol`, every other value equal.
void require_close(const nlohmann::json& a, const nlohmann::json& b, double tol, const std::string& where = "") {
  INFO(where);
  REQUIRE(a.type() == b.type());
  if (a.is_number()) {
    CHECK(a.get<double>() == Approx(b.get<double>()).margin(tol));
  } else if (a.is_object()) {
    REQUIRE(a.size() == b.size());
    for (auto it = a.begin(); it != a.end(); ++it) require_close(*it, b.at(it.key()), tol, where + "/" + it.key());
  } else if (a.is_array()) {
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) require_close(a[i], b[i], tol, where + "/" + std::to_string(i));
  } else {
    CHECK(a == b);
  }
}

}  // namespace

TEST_CASE("a rotation maps the panel onto the upright screen and the picture back, for all four angles") {
  for (int deg : {0, 90, 180, 270}) {
    INFO(deg);
    const Rotation r{deg};
    const int w = 1080, h = 1920;  // the output
    const int lw = r.logical_width(w, h), lh = r.logical_height(w, h);
    CHECK((deg % 180 ? lw == 1920 && lh == 1080 : lw == 1080 && lh == 1920));
    const auto m = r.to_logical();
    // A logical point drawn on the output and touched there comes back.
    for (glm::vec2 p : {glm::vec2{0, 0}, glm::vec2{100, 40}, glm::vec2{float(lw), float(lh) / 2}}) {
      const glm::vec2 o = r.on_output(p, w, h);
      const double nx = o.x / w, ny = o.y / h;
      CHECK((m[0] * nx + m[1] * ny + m[2]) * lw == Approx(p.x).margin(1e-3));
      CHECK((m[3] * nx + m[4] * ny + m[5]) * lh == Approx(p.y).margin(1e-3));
    }
  }
}

TEST_CASE("fandeck replay --rotation 90 on a portrait output gives the fan state of the touches turned by hand") {
  const std::string bin = FANDECK_BIN, out = "/tmp/fandeck-rotation-" + std::to_string(::getpid());
  {
    std::ofstream panel(out + "-panel.yml");
    write_libinput_record(turned_onto_panel(read_recording(tour)), panel);
  }
  auto turned = run(bin + " replay " + out + "-panel.yml --rotation 90 --size 1080x1920 --headless --fast --dump-state " +
                    out + "-turned.json --screenshot " + out + "-turned.png");
  auto upright = run(bin + " replay " + tour + " --size 1920x1080 --headless --fast --dump-state " + out + "-upright.json");
  REQUIRE(turned.status == 0);
  REQUIRE(upright.status == 0);
  const auto a = read_json(out + "-turned.json"), b = read_json(out + "-upright.json");
  // The tour did its scenes (the locked fan was moved away from its home)
  // on the upright screen in both runs.
  const auto& pivot = b["fan"]["cover"]["pivot"];
  CHECK(std::hypot(pivot[0].get<double>() - 960, pivot[1].get<double>() - 0.85 * 1080) > 100);
  require_close(a, b, 0.05);
  for (const char* x : {"-panel.yml", "-turned.json", "-upright.json", "-turned.png"}) std::remove((out + x).c_str());
  CHECK(run(bin + " replay " + tour + " --rotation 45 --headless --fast").status != 0);
}

TEST_CASE("a rotated table draws the fan turned onto the output") {
  Config c = default_config();
  c.display.rotation = 90;
  Table turned(table_options(c, 1080, 1920));
  Table upright(table_options(default_config(), 1920, 1080));
  CHECK(turned.options().width == 1920);
  CHECK(turned.options().height == 1080);
  RendererOptions o;
  o.width = 1080;
  o.height = 1920;
  auto a = Renderer::create(o);
  o.width = 1920;
  o.height = 1080;
  auto b = Renderer::create(o);
  REQUIRE(a);
  REQUIRE(b);
  a->style() = on_output(a->style(), turned.options().rotation);
  // A plain backdrop: the renderer's gradient and vignette follow the output.
  for (Renderer* x : {a.get(), b.get()}) {
    x->style().background_bottom = x->style().background_top;
    x->style().vignette = 0;
  }
  a->draw(on_output(turned.snapshot(), turned.options().rotation, 1080, 1920));
  b->draw(upright.snapshot());
  // Point by point the turned picture is the upright one (edges and the
  // labels' anti-aliasing may round the other way).
  const Rotation r{90};
  int compared = 0, same = 0, fan = 0, fan_same = 0;
  for (int y = 2; y < 1080; y += 12)
    for (int x = 2; x < 1920; x += 12) {
      const glm::vec2 q = r.on_output({x + 0.5f, y + 0.5f}, 1080, 1920);
      const Rgba pa = a->read_pixel(int(q.x), int(q.y)), pb = b->read_pixel(x, y);
      ++compared;
      // Shading is computed per output pixel: allow a few levels.
      const bool near = std::abs(pa.r - pb.r) <= 6 && std::abs(pa.g - pb.g) <= 6 && std::abs(pa.b - pb.b) <= 6;
      same += near;
      const bool on_fan = !(pb == b->read_pixel(2, 2));
      fan += on_fan;
      fan_same += on_fan && near;
    }
  INFO(fan << " samples on the fan, " << fan_same << " the same");
  CHECK(fan > compared / 20);  // the fan covers part of the screen
  CHECK(fan_same >= fan * 99 / 100);
  CHECK(same >= compared * 98 / 100);
}

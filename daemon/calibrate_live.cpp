// `fandeck calibrate` live: the five targets full screen, one at a time.
#include <SDL.h>
#include <poll.h>

#include <ostream>

#include "daemon/calibrate.h"
#include "daemon/commands.h"
#include "daemon/config.h"
#include "daemon/run_display.h"
#include "daemon/run_sources.h"
#include "renderer/renderer.h"

namespace fandeck {

namespace {

// The targets' screen: the output as the panel is (no rotation: the
// calibration is the panel's own, rotation applies after it).
std::unique_ptr<Renderer> open_screen(const DisplaySettings& d, bool window, std::ostream& err) {
  RendererOptions o = renderer_options(d, window);
  o.title = "fandeck calibrate";
  std::string why;
  auto r = Renderer::create(o, &why);
  if (!r) err << "fandeck calibrate: cannot open the display: " << why << '\n';
  return r;
}

void show_target(Renderer& screen, std::size_t i) {
  Overlay o;
  const glm::dvec2 t = calibration_targets[i];
  o.touches.push_back({static_cast<int>(i + 1), {float(t.x * screen.width()), float(t.y * screen.height())}});
  o.gesture = "calibrate: tap the point " + std::to_string(i + 1) + " of 5";
  screen.draw(Display::nothing(), &o);
  screen.present();
}

// False when the window was closed or Escape pressed.
bool keep_going() {
  SDL_Event ev;
  while (SDL_PollEvent(&ev))
    if (ev.type == SDL_QUIT || (ev.type == SDL_KEYDOWN && ev.key.keysym.sym == SDLK_ESCAPE)) return false;
  return true;
}

}  // namespace

int calibrate_live(const CalibrateOptions& o, std::ostream& out, std::ostream& err) {
  const std::optional<Config> loaded = load_config_or_default(o.config_path, err);
  if (!loaded) return exit_bad_input;
  const Config& cfg = *loaded;
  auto touch = open_touch(cfg.touch, err);
  if (!touch || !touch->connected()) {
    err << "fandeck calibrate: no touchscreen (stop fandeck first: systemctl stop fandeck)\n";
    return exit_failure;
  }
  auto screen = open_screen(cfg.display, o.window, err);
  if (!screen) return exit_failure;
  std::vector<TouchFrame> frames;
  std::size_t done = 0;
  show_target(*screen, 0);
  while (done < calibration_targets.size()) {
    pollfd p{touch->fd(), POLLIN, 0};
    ::poll(&p, 1, 100);  // SDL's queue is pumped between
    if (!keep_going()) {
      err << "fandeck calibrate: cancelled\n";
      return exit_failure;
    }
    if (p.revents & POLLIN) touch->read(frames);
    if (const std::size_t n = taps(frames).size(); n != done) {
      done = n;
      if (done < calibration_targets.size()) show_target(*screen, done);
    }
  }
  const auto c = fit(taps(frames), touch->surface());
  if (!c) {
    err << "fandeck calibrate: the taps do not determine a calibration; try again\n";
    return exit_failure;
  }
  out << to_json(*c) << '\n';
  err << "fandeck calibrate: residual " << c->residual_mm << " mm\n";
  if (o.write_path.empty()) {
    out << udev_line(*c) << '\n';
    return exit_ok;
  }
  std::string why;
  if (!write_calibration(o.write_path, *c, &why)) {
    err << why << '\n';
    return exit_failure;
  }
  err << "fandeck calibrate: written to " << o.write_path << " ([touch] calibration)\n";
  return exit_ok;
}

}  // namespace fandeck

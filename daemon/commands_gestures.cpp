// fandeck gestures FILE [--size WxH]: the recogniser on a recording, with
// the whole surface as one part that binds every gesture.
#include <iostream>

#include "daemon/cli_input.h"
#include "daemon/commands.h"
#include "daemon/gesture_json.h"
#include "daemon/replay_clock.h"

namespace fandeck {

namespace {

int gestures(const InputArgs& a, const std::string& size) {
  try {
    ScreenSize screen;
    if (!size.empty()) {
      double w = 0, h = 0;
      if (!parse_size(size, w, h)) throw InputError("--size", "must be WxH in pixels, got '" + size + "'");
      screen = {static_cast<int>(w), static_cast<int>(h)};
    }
    DecoderOptions opt;
    Recording rec = open_recording(a, opt);
    auto frames = decode_all(rec.device, rec.events, opt);
    Recognizer r;
    for (const Gesture& g : recognise_all(r, frames)) std::cout << to_json(g, screen).dump() << '\n';
    std::cout.flush();
    return finish(rec, "recognised");
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return exit_bad_input;
  }
}

}  // namespace

void add_gesture_commands(CLI::App& app, int* result) {
  static InputArgs args;
  static std::string size;
  auto* g = app.add_subcommand("gestures", "Recognise the gestures of a recording, one JSON line each");
  add_input_args(g, args);
  g->add_option("--size", size, "screen size WxH in pixels for x, y, vx, vy (default 1920x1080)");
  g->callback([result] { *result = gestures(args, size); });
}

}  // namespace fandeck

// fandeck frames | convert | devices: the input stage on its own.
#include <linux/input.h>

#include <iostream>


#include "daemon/cli_input.h"
#include "daemon/commands.h"
#include "daemon/config.h"
#include "daemon/frame_json.h"
#include "daemon/libinput_seat.h"
#include "daemon/live_input.h"
#include "daemon/mt_decoder.h"
#include "daemon/protocol_a.h"
#include "daemon/recording.h"
#include "daemon/touchscreen_route.h"

namespace fandeck {

namespace {

// Live frames, the integrator's `libinput debug-events`.
int live_frames(const LiveArgs& a) {
  try {
    auto src = open_live(a);
    TouchSource& s = *src;
    if (!a.seat.empty()) std::cerr << "fandeck frames: listening on seat " << a.seat << std::endl;
    const LiveEnd end = read_live(s, a.seconds, [](const TouchFrame& f) {
      std::cout << to_json(f).dump() << std::endl;  // a line at a time: someone is watching
    }, [&s] {
      std::cerr << "fandeck frames: reading " << s.describe() << std::endl;
      return false;
    });
    if (end == LiveEnd::removed) std::cerr << "fandeck frames: the device was removed\n";
    return exit_ok;
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::runtime_error& e) {
    std::cerr << "fandeck frames: " << e.what() << '\n';
    return exit_failure;
  }
}

int frames(const InputArgs& a, const LiveArgs& live) {
  const int given = !a.path.empty() + !live.device.empty() + !live.seat.empty();
  if (given != 1) {
    std::cerr << "fandeck frames: give one of FILE, --device NODE or --seat SEAT\n";
    return exit_failure;
  }
  if (a.path.empty()) {
    LiveArgs l = live;
    l.surface = a.surface;
    return live_frames(l);
  }
  try {
    DecoderOptions opt;
    Recording rec = open_recording(a, opt);
    MtDecoder decoder(rec.device, opt);
    for (const RawEvent& e : rec.events)
      if (auto f = decoder.feed(e)) std::cout << to_json(*f).dump() << '\n';
    std::cout.flush();
    return finish(rec, "decoded");
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return exit_bad_input;
  }
}

int convert(const InputArgs& a, const std::string& out_path, bool slots) {
  try {
    Recording rec = read_recording(a.path, a.desc);
    if (slots && rec.device.is_protocol_a()) rec = to_protocol_b(rec);
    if (!write_recording_file(rec, out_path)) return exit_failure;
    return finish(rec, "converted");
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return exit_bad_input;
  }
}

// `fandeck devices`: each touchscreen with the table it maps to.
int devices_command(const std::string& path, std::ostream& out, std::ostream& err) {
  const std::optional<Config> config = load_config_or_default(path, err);
  if (!config) return exit_bad_input;
  const TouchscreenRoute route(*config);
  return list_touch_devices(out, err, [&route](const TouchscreenId& id) { return route.table_for(id); });
}

}  // namespace

void add_input_commands(CLI::App& app, int* result) {
  static InputArgs frames_args, convert_args;
  static LiveArgs live;
  static std::string out_path = "-";
  static bool slots = false;

  auto* f = app.add_subcommand("frames", "Decode a recording, or read a touchscreen, into touch frames, one JSON line each");
  add_input_args(f, frames_args);
  f->get_option("FILE")->required(false);
  f->add_option("--device", live.device, "read this evdev node live (libevdev) instead of a file");
  f->add_option("--seat", live.seat, "read this udev seat's touchscreens live (libinput) instead of a file");
  f->add_option("--seconds", live.seconds, "stop live reading after this long (default: SIGINT, SIGTERM or removal)")
      ->check(CLI::PositiveNumber);
  f->callback([result] { *result = frames(frames_args, live); });
  add_record_command(app, result);

  auto* c = app.add_subcommand("convert", "Convert a recording to libinput record YAML");
  add_input_args(c, convert_args);
  c->add_option("-o,--output", out_path, "output file (default: stdout)");
  c->add_flag("--slots", slots, "turn protocol A (SYN_MT_REPORT) into slotted protocol B, via mtdev");
  c->callback([result] { *result = convert(convert_args, out_path, slots); });

  static std::string devices_config;
  auto* d = app.add_subcommand("devices", "List the touch devices libinput sees on seat0, and the table each maps to");
  d->add_option("--config", devices_config, "configuration file with the [[table]] sections (default: the installed file)");
  d->callback([result] { *result = devices_command(devices_config, std::cout, std::cerr); });
}

}  // namespace fandeck

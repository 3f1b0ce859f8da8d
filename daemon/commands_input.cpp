// fandeck frames | convert | devices: the input stage on its own.
#include <linux/input.h>

#include <fstream>
#include <iostream>

#include "daemon/cli_input.h"
#include "daemon/commands.h"
#include "daemon/frame_json.h"
#include "daemon/libinput_seat.h"
#include "daemon/mt_decoder.h"
#include "daemon/protocol_a.h"
#include "daemon/recording.h"

namespace fandeck {

namespace {

int frames(const InputArgs& a) {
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
    std::ofstream file;
    if (out_path != "-") {
      file.open(out_path);
      if (!file) {
        std::cerr << out_path << ": cannot write\n";
        return exit_failure;
      }
    }
    write_libinput_record(rec, out_path == "-" ? std::cout : file);
    return finish(rec, "converted");
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return exit_bad_input;
  }
}

}  // namespace

void add_input_commands(CLI::App& app, int* result) {
  static InputArgs frames_args, convert_args;
  static std::string out_path = "-";
  static bool slots = false;

  auto* f = app.add_subcommand("frames", "Decode a recording into touch frames, one JSON line each");
  add_input_args(f, frames_args);
  f->callback([result] { *result = frames(frames_args); });

  auto* c = app.add_subcommand("convert", "Convert a recording to libinput record YAML");
  add_input_args(c, convert_args);
  c->add_option("-o,--output", out_path, "output file (default: stdout)");
  c->add_flag("--slots", slots, "turn protocol A (SYN_MT_REPORT) into slotted protocol B, via mtdev");
  c->callback([result] { *result = convert(convert_args, out_path, slots); });

  auto* d = app.add_subcommand("devices", "List the touch devices libinput sees on seat0");
  d->callback([result] { *result = list_touch_devices(std::cout, std::cerr); });
}

}  // namespace fandeck

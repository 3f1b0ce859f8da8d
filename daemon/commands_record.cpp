// fandeck record --device NODE | --seat SEAT -o FILE [--seconds S]: what a
// touchscreen sends, as `libinput record` YAML, for bug reports and new
// test traces. The raw evdev stream is recorded through libevdev (as
// libinput record does); --seat finds the seat's first touchscreen through
// libinput. The file is written when the recording ends: --seconds, SIGINT,
// SIGTERM or the device's removal.
#include <linux/input.h>

#include <iostream>

#include "daemon/cli_input.h"
#include "daemon/commands.h"
#include "daemon/evdev_source.h"
#include "daemon/libinput_seat.h"
#include "daemon/live_input.h"
#include "daemon/recording.h"

namespace fandeck {

namespace {

// The seat's first touchscreen, waiting for one to appear; empty if the
// wait ended (time, a signal) first.
std::string first_touchscreen(const std::string& seat, double seconds) {
  LibinputSource src(seat);
  std::cerr << "fandeck record: listening on seat " << seat << std::endl;
  std::string node;
  read_live(src, seconds, [](const TouchFrame&) {}, [&] {
    node = src.nodes().front();
    return true;
  });
  return node;
}

int write_recording(Recording& rec, const std::string& out_path) {
  if (!rec.events.empty()) {
    const std::int64_t t0 = rec.events.front().t_us;
    for (RawEvent& e : rec.events) e.t_us -= t0;  // a recording's times start at 0
  }
  if (!write_recording_file(rec, out_path)) return exit_failure;
  return exit_ok;
}

int record(const LiveArgs& a, const std::string& out_path) {
  if (a.device.empty() == a.seat.empty()) {
    std::cerr << "fandeck record: give one of --device NODE or --seat SEAT\n";
    return exit_failure;
  }
  try {
    const std::string node = !a.device.empty() ? a.device : first_touchscreen(a.seat, a.seconds);
    if (node.empty()) {
      std::cerr << "fandeck record: no touchscreen appeared on " << a.seat << '\n';
      return exit_failure;
    }
    EvdevSource src(node);
    Recording rec;
    rec.format = RecordingFormat::libinput_record;
    rec.device = src.device();
    std::size_t frames = 0;
    src.on_event = [&](const RawEvent& e) { rec.events.push_back(e); };
    read_live(src, a.seconds, [&](const TouchFrame&) { ++frames; }, [&] {
      std::cerr << "fandeck record: recording " << src.describe() << std::endl;  // SIGINT is handled from here
      return false;
    });
    // A recording cut mid-frame ends with that frame's SYN_REPORT missing:
    // keep the events up to the last complete frame.
    while (!rec.events.empty() && !(rec.events.back().type == EV_SYN && rec.events.back().code == SYN_REPORT))
      rec.events.pop_back();
    const int rc = write_recording(rec, out_path);
    if (rc == exit_ok)
      std::cerr << "fandeck record: " << rec.events.size() << " events, " << frames << " touch frames, to "
                << out_path << '\n';
    return rc;
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::runtime_error& e) {
    std::cerr << "fandeck record: " << e.what() << '\n';
    return exit_failure;
  }
}

}  // namespace

void add_record_command(CLI::App& app, int* result) {
  static LiveArgs args;
  static std::string out_path;
  auto* r = app.add_subcommand("record", "Record a touchscreen as libinput record YAML (for bug reports)");
  r->add_option("--device", args.device, "the evdev node to record");
  r->add_option("--seat", args.seat, "record the first touchscreen libinput finds on this udev seat");
  r->add_option("-o,--output", out_path, "output file, - for stdout")->required();
  r->add_option("--seconds", args.seconds, "stop after this long (default: SIGINT, SIGTERM or removal)")
      ->check(CLI::PositiveNumber);
  r->callback([result] { *result = record(args, out_path); });
}

}  // namespace fandeck

// `libinput record` YAML (format version 1, the only one libinput has
// written, from 1.11 to today), read in one pass with yaml-cpp's
// event-driven parser:
//
//   version: 1
//   ndevices: 1
//   devices:
//   - node: /dev/input/event5
//     evdev:
//       name: "..."            id: [bus, vendor, product, version]
//       codes: {type: [code, ...]}
//       absinfo: {code: [min, max, fuzz, flat, resolution]}
//       properties: [prop, ...]
//     events:
//     - evdev:
//       - [sec, usec, type, code, value]
//     - libinput: ...        (with --with-libinput; ignored)
//
// Only each device's `evdev` description becomes a tree (bounded in
// nodes); events go straight into the recording and everything else is
// skipped, so memory is the events plus a constant. A YAML error keeps the
// events read before it: the damage is found in the same pass.
#include <linux/input.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "daemon/libinput_record_device.h"
#include "daemon/record_stream.h"
#include "daemon/recording.h"

namespace fandeck {

namespace {

// Throws InputError "path:line: binary data" at the first NUL byte.
void refuse_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  std::vector<char> buf(1 << 16);
  long line = 1;
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    const char* b = buf.data();
    const char* nul = static_cast<const char*>(std::memchr(b, '\0', n));
    line += std::count(b, nul ? nul : b + n, '\n');
    if (nul) throw InputError(path + ":" + std::to_string(line), "binary data, not a libinput recording");
  }
}

}  // namespace

Recording read_libinput_record(const std::string& path) {
  refuse_binary(path);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  // `max_events` bounds what a file of this size can honestly hold: YAML
  // aliases could otherwise expand a small file into billions of events.
  RecordStream stream(path, (ec ? 0 : static_cast<std::size_t>(size)) / 8 + 16);
  try {
    YAML::Parser parser(in);
    parser.HandleNextDocument(stream);
  } catch (const YAML::ParserException& e) {
    return stream.finish(RecordStream::Broken{e.mark.line + 1, e.msg});
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1), e.msg);
  }
  return stream.finish(std::nullopt);
}

}  // namespace fandeck

// Shared by the reader fuzz targets: the bytes as a file (the readers take
// paths), read, decoded, and for protocol A converted as `convert --slots`.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "daemon/mt_decoder.h"
#include "daemon/protocol_a.h"
#include "daemon/recording.h"

namespace fandeck::fuzz {

template <typename Read>
void read_and_decode(const std::uint8_t* data, std::size_t size, const char* ext, Read read) {
  static const std::string path =
      (access("/dev/shm", W_OK) == 0 ? "/dev/shm/fandeck-fuzz-" : "/tmp/fandeck-fuzz-") + std::to_string(getpid()) + ext;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    Recording r = read(path);
    DecoderOptions opt;
    opt.source = path;
    decode_all(r.device, r.events, opt);
    if (r.device.is_protocol_a()) {
      Recording b = to_protocol_b(r);
      std::ostringstream yaml;
      write_libinput_record(b, yaml);
    }
  } catch (const InputError&) {
    // "path:line: reason": the answer to bad bytes.
  }
  std::remove(path.c_str());
}

}  // namespace fandeck::fuzz

// libFuzzer target: the `libinput record` YAML reader, then the decoder.
#include "fuzz_recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fandeck::fuzz::read_and_decode(data, size, ".yaml", [](const std::string& p) { return fandeck::read_libinput_record(p); });
  return 0;
}

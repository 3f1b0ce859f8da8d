// libFuzzer target: the evemu reader, then the decoder behind it.
#include "fuzz_recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fandeck::fuzz::read_and_decode(data, size, ".evemu", [](const std::string& p) { return fandeck::read_evemu(p); });
  return 0;
}

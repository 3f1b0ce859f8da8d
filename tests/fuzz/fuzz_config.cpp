// libFuzzer target: the TOML configuration reader (depth guard and toml++).
#include <cstdint>
#include <string_view>

#include "daemon/config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (1 << 20)) return 0;  // load_config refuses more
  fandeck::parse_config(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.toml");
  return 0;
}

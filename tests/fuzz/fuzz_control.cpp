// libFuzzer target: the control socket's command parser, line by line as
// the server splits them.
#include <cstdint>
#include <string_view>

#include "daemon/control_command.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view all(reinterpret_cast<const char*>(data), size);
  while (!all.empty()) {
    const std::size_t nl = all.find('\n');
    fandeck::parse_control_command(all.substr(0, nl));
    all = nl == std::string_view::npos ? std::string_view() : all.substr(nl + 1);
  }
  return 0;
}

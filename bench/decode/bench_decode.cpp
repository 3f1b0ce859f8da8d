// bench-decode: MT decoder throughput on the largest trace (the 13.9 s Dell
// Canvas recording, 5 slots), and the process' peak memory.
//   {"trace":..., "events":..., "frames":..., "events_per_s":..., "peak_rss_kb":...}
// Reading the file is timed separately (parse_events_per_s): it is YAML or
// text parsing, not decoding.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "daemon/mt_decoder.h"
#include "daemon/recording.h"

using namespace fandeck;
using clock_type = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string path = argc > 1 ? argv[1] : std::string(FANDECK_TRACES) + "/evemu-devices_dell-canvas-touch_multi.evemu";
  auto t0 = clock_type::now();
  Recording rec = read_recording(path);
  double parse_s = std::chrono::duration<double>(clock_type::now() - t0).count();

  // Decode the trace repeatedly for at least half a second.
  std::size_t events = 0, frames = 0;
  auto start = clock_type::now();
  double elapsed = 0;
  do {
    MtDecoder d(rec.device);
    for (const RawEvent& e : rec.events)
      if (auto f = d.feed(e)) frames += f->contacts.size() > 0;
    events += rec.events.size();
    elapsed = std::chrono::duration<double>(clock_type::now() - start).count();
  } while (elapsed < 0.5);

  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf(
      "{\"trace\":\"%s\",\"events\":%zu,\"frames_per_pass\":%zu,\"events_per_s\":%.0f,"
      "\"parse_events_per_s\":%.0f,\"peak_rss_kb\":%ld}\n",
      path.substr(path.rfind('/') + 1).c_str(), rec.events.size(), frames / (events / rec.events.size()),
      events / elapsed, rec.events.size() / parse_s, ru.ru_maxrss);
  return 0;
}

// bench-soak [--hours H] [--seed N] [--check] [--verbose]: a simulated day at the table
// (bench/soak/soak.h), at full speed. Prints one JSON object:
//   simulated_h, wall_s        the day simulated and what it took
//   rss_start_kb, rss_end_kb   resident memory before and after the day
//   max_frame_us               the slowest frame: fed to the table and stepped
//   nan_repairs                non-finite values repaired or seen (none expected)
//   fan_at_rest_at_end         the fan asleep once the last visitor left
//   frames, draws, visits, gestures, max_draw_us, unsettled (visits after
//   which the fan still moved a minute later)
// --check: exit 1 unless no NaN, the fan at rest and no unsettled visit
// (the ctest smoke test; times are never checked). --verbose: a line on
// stderr per visit (where the fan was left, whether it still moves).
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/soak/soak.h"

namespace {

long rss_kb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  fandeck::soak::SoakOptions options;
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--hours" && i + 1 < argc) options.hours = std::stod(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) options.seed = std::stoull(argv[++i]);
    else if (a == "--check") check = true;
    else if (a == "--verbose") options.verbose = true;
    else {
      std::fprintf(stderr, "usage: bench-soak [--hours H] [--seed N] [--check] [--verbose]\n");
      return 2;
    }
  }
  fandeck::soak::Soak soak(options);
  const long rss_start = rss_kb();
  const auto t0 = std::chrono::steady_clock::now();
  const fandeck::soak::SoakResult r = soak.run();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::ordered_json j;
  j["simulated_h"] = options.hours;
  j["wall_s"] = wall_s;
  j["rss_start_kb"] = rss_start;
  j["rss_end_kb"] = rss_kb();
  j["max_frame_us"] = r.max_frame_us;
  j["nan_repairs"] = r.nan_repairs;
  j["fan_at_rest_at_end"] = r.fan_at_rest_at_end;
  j["frames"] = r.frames;
  j["draws"] = r.draws;
  j["visits"] = r.visits;
  j["gestures"] = r.gestures;
  j["max_draw_us"] = r.max_draw_us;
  j["unsettled"] = r.unsettled;
  std::printf("%s\n", j.dump().c_str());
  if (check && (r.nan_repairs != 0 || !r.fan_at_rest_at_end || r.unsettled != 0 || r.gestures == 0)) return 1;
  return 0;
}

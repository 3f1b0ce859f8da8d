// bench-fan: the default fan's figures, each named with its unit, one JSON
// object. The scenarios (bench/fan/*.cpp) drive the fan through its intent
// API only, so the figures follow the fan's behaviour, not its insides.
//
// bench-fan --quick leaves out the long ones (10^5 random drags, step cost)
// and exits 1 if a figure of the feel is missing or not finite (CTest runs
// it so: the scenarios keep working as the fan changes). bench-fan --cost
// gives only the step cost (a few seconds: for comparing builds in turn).
#include <cmath>
#include <cstdio>
#include <cstring>

#include "bench/fan/rig.h"

using namespace fandeck;
using namespace fandeck::bench;

namespace {

bool finite_numbers(const Json& j) {
  if (j.is_number()) return std::isfinite(j.get<double>());
  if (j.is_array()) {
    for (const Json& e : j)
      if (!finite_numbers(e)) return false;
    return !j.empty();
  }
  return j.is_boolean();
}

int check(const Json& out) {
  int missing = 0;
  for (const char* key :
       {"detach_jerk_px", "lock_jiggle_deg_weak", "lock_jiggle_deg_strong", "reorient_overshoot_deg_weak",
        "reorient_overshoot_deg_strong", "grid_overshoot_px_weak", "grid_overshoot_px_strong",
        "lucky_shot_capture_pct_at_0_20_35_60_deg", "group_hold_error_deg", "bloom_visible_min_pct",
        "settle_s_open", "settle_s_close", "settle_s_bloom", "settle_s_fold", "settle_s_leaf", "settle_s_grid",
        "settle_s_ungrid", "settle_s_reorient"})
    if (!out.contains(key) || !finite_numbers(out[key])) {
      std::fprintf(stderr, "bench-fan: %s missing or not finite\n", key);
      ++missing;
    }
  if (out["lucky_shot_capture_pct_at_0_20_35_60_deg"].size() != 4) ++missing;
  return missing ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const bool cost = argc > 1 && std::strcmp(argv[1], "--cost") == 0;
  Json out;
  const FanParams params;
  out["fan"] = {{"categories", 12}, {"sub_blades_per_category", 8}, {"step_hz", params.world.step_hz},
                {"substeps", params.world.substeps}, {"iterations", params.world.iterations},
                {"screen_px", {kScreenW, kScreenH}}};
  if (cost) {
    measure_step_cost(out);
    std::printf("%s\n", out.dump(1).c_str());
    return 0;
  }
  measure_drag_and_settle(out);
  measure_settle(out);
  measure_grouping(out);
  measure_lock(out);
  measure_reorient(out);
  measure_grid(out);
  measure_detach(out);
  measure_lucky_shot(out);
  measure_bloom_visibility(out);
  if (!quick) {
    measure_ordering(out);
    measure_step_cost(out);
  }
  std::printf("%s\n", out.dump(1).c_str());
  return quick ? check(out) : 0;
}

// Settle times: from an intent until the fan rests (nothing moving, nothing
// in flight), in seconds of the fan's own clock.
#include "bench/fan/rig.h"

namespace fandeck::bench {

void measure_settle(Json& out) {
  Rig rig;
  rig.fan.tap(kCover, rig.t);
  out["settle_s_close"] = rig.settle(10);
  rig.fan.tap(kCover, rig.t);
  out["settle_s_open"] = rig.settle(10);
  rig.fan.tap(blade(5), rig.t);
  out["settle_s_bloom"] = rig.settle(10);
  rig.fan.tap(blade(5), rig.t);
  out["settle_s_fold"] = rig.settle(10);
  rig.fan.reorient(2, rig.t);
  out["settle_s_reorient"] = rig.settle(10);
  rig.fan.reorient(-1, rig.t);
  rig.settle(10);
  rig.fan.set_grid(true, rig.t);
  out["settle_s_grid"] = rig.settle(10);
  rig.fan.set_grid(false, rig.t);
  out["settle_s_ungrid"] = rig.settle(10);
}

}  // namespace fandeck::bench

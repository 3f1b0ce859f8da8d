// What the GPU path's pieces cost the GL underneath (bench-render --shade-costs).
#pragma once

#include <nlohmann/json.hpp>

namespace fandeck::bench {

// {"device", "strips":[{"width_px","ns_per_px"}], "fit":{"ns_per_px","ns_per_edge_px"},
//  "large_quad_ns_per_px":{"textured_blended","flat"}, "ns_per_small_triangle"},
// or {"skipped": why} where no accelerated renderer opens.
nlohmann::json shade_costs();

}  // namespace fandeck::bench

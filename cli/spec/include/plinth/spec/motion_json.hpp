#pragma once
// `plinth motion info` as JSON (docs/motions.md): what a site-defined set was made from and how
// it complies, each floor's code check, and a pair's direction-independent measures.
#include <nlohmann/json.hpp>

#include "plinth/objects/ground_motion.hpp"
#include "plinth/spec/spec.hpp"

namespace plinth::cli {

// {"method", "target", "damping", "band", "mean_over_target_min"/"_max" (and their periods),
//  "passes_90_percent_rule", "mean_pga_g", "design_pga_g", "mean_pga_at_least_design",
//  "scale_factors" (scaled sets), "second_components" (pairs)}.
nlohmann::ordered_json site_json(const SiteSummary& s);
// {"motion", "z_over_h", "building_period", "support_period", "ground_pga_g", "floor_pfa_g",
//  "amplification", "demand_ratio", "code": {"asce7_16", "asce7_22", "ec8"}}.
nlohmann::ordered_json floor_json(const FloorCheck& c);
// Adds "site" and "floors" to `out` when the set has them.
void add_set_reports(const MotionSet& set, nlohmann::ordered_json& out);
// A pair's measures are those of its first component (`j`), plus the direction-independent
// peak; `j` unchanged for a single component.
nlohmann::ordered_json pair_info(const GroundMotion& m, nlohmann::ordered_json j, double gravity_mps2);

}  // namespace plinth::cli

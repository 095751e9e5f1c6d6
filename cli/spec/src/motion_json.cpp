#include "plinth/spec/motion_json.hpp"

#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/site.hpp"

namespace plinth::cli {

nlohmann::ordered_json site_json(const SiteSummary& s) {
  const auto& c = s.compliance;
  nlohmann::ordered_json out{{"method", s.method},
                             {"target", s.target.label()},
                             {"damping", target_damping(s.target)},
                             {"band", {{"min", s.band.min_s}, {"max", s.band.max_s}, {"points", s.band.points}}},
                             {"mean_over_target_min", c.min_ratio},
                             {"mean_over_target_min_period", c.min_ratio_period_s},
                             {"mean_over_target_max", c.max_ratio},
                             {"mean_over_target_max_period", c.max_ratio_period_s},
                             {"passes_90_percent_rule", c.passes_90},
                             {"mean_pga_g", c.mean_pga_mps2 / kStandardGravity},
                             {"design_pga_g", c.design_pga_mps2 / kStandardGravity},
                             // EN 1998-1 §3.2.3.1.2 (4b): the mean zero-period value at least a_g S.
                             {"mean_pga_at_least_design", c.mean_pga_mps2 >= c.design_pga_mps2}};
  if (!s.scale_factors.empty()) out["scale_factors"] = s.scale_factors;
  if (s.second_compliance) {  // a set of pairs: the figures above are the first components'
    const auto& c2 = *s.second_compliance;
    out["second_components"] = {{"mean_over_target_min", c2.min_ratio},
                                {"mean_over_target_max", c2.max_ratio},
                                {"passes_90_percent_rule", c2.passes_90},
                                {"mean_pga_g", c2.mean_pga_mps2 / kStandardGravity}};
  }
  return out;
}

nlohmann::ordered_json floor_json(const FloorCheck& c) {
  return {{"motion", c.motion},
          {"z_over_h", c.z_over_h},
          {"building_period", c.building_period_s},
          {"support_period", c.component_period_s},
          {"ground_pga_g", c.ground_pga_mps2 / kStandardGravity},
          {"floor_pfa_g", c.floor_pfa_mps2 / kStandardGravity},
          {"amplification", c.amplification},
          {"demand_ratio", c.demand_ratio},
          {"code",
           {{"asce7_16", {{"factor", c.asce7_16_factor}, {"demand_ratio", c.asce7_16_demand_ratio}}},
            {"asce7_22", {{"factor", c.asce7_22_factor}, {"demand_ratio", c.asce7_22_demand_ratio}}},
            {"ec8", {{"factor", c.ec8_factor}, {"demand_ratio", c.ec8_demand_ratio}}}}}};
}

void add_set_reports(const MotionSet& set, nlohmann::ordered_json& out) {
  if (set.site) out["site"] = site_json(*set.site);
  if (!set.floors.empty()) {
    out["floors"] = nlohmann::ordered_json::array();
    for (const auto& f : set.floors) out["floors"].push_back(floor_json(f));
  }
}

// A pair's measures are those of its first component, plus the direction-independent peak.
nlohmann::ordered_json pair_info(const GroundMotion& m, nlohmann::ordered_json j, double gravity_mps2) {
  if (!m.is_pair()) return j;
  j["components"] = 2;
  j["rotd100_pga_g"] = rotd100_pga(m) / gravity_mps2;
  j["rotd100_demand_ratio"] = rotd100_demand_ratio(m);
  return j;
}

}  // namespace plinth::cli

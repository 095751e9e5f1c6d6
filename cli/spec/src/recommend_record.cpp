#include "plinth/spec/recommend_record.hpp"

#include <algorithm>
#include <cmath>

namespace plinth::cli {

using nlohmann::ordered_json;

double code_demand_ratio(const FloorCheck& f) {
  return std::max({f.asce7_16_demand_ratio, f.asce7_22_demand_ratio, f.ec8_demand_ratio});
}

ordered_json conservation_record_json(const RecommendSpec& spec, const Recommendation& r, const RunRecord& run) {
  const RecommendProblem& p = spec.problem;
  ordered_json j;
  auto typed = [&](const char* key) -> ordered_json {
    return run.typed.is_object() && run.typed.contains(key) ? ordered_json(run.typed.at(key)) : ordered_json(nullptr);
  };
  j["description"] = typed("description");
  j["object"] = typed("object");
  j["clearance"] = typed("clearance");
  j["spec_file"] = run.spec_file.empty() ? ordered_json(nullptr) : ordered_json(run.spec_file);
  j["files"] = input_files_json(run.files);
  ordered_json c;
  c["name"] = r.uplift_criterion == UpliftCriterion::Safeguard ? "safeguard" : "rigid";
  if (r.uplift_criterion == UpliftCriterion::Safeguard) {
    c["safety_factor"] = r.safeguard.safety_factor;
    c["footprint_loss"] = r.safeguard.footprint_loss_m;
    c["footprint_loss_fraction"] = r.safeguard.footprint_loss_fraction;
    c["limit_demand_ratio"] = std::isfinite(r.safeguard_limit_ratio) ? ordered_json(r.safeguard_limit_ratio) : nullptr;
  }
  c["rocking_limit"] = p.limits.max_theta_over_alpha ? ordered_json(*p.limits.max_theta_over_alpha) : "no_uplift";
  c["max_acceleration"] = p.limits.max_abs_acceleration_mps2 ? ordered_json(*p.limits.max_abs_acceleration_mps2) : nullptr;
  c["pad_scatter"] = p.pad.mu_s_scatter;
  c["mu_k_ratio"] = {p.pad.mu_k_ratio_min, p.pad.mu_k_ratio_max};
  c["required_fraction"] = p.required_fraction;
  j["criterion"] = c;
  const ordered_json prov = provenance();  // items() refers to it: keep it alive over the loop
  for (const auto& [key, value] : prov.items()) j[key] = value;
  return j;
}

ordered_json site_checks_json(const Recommendation& r, const RunRecord& run) {
  ordered_json j;
  if (run.site) {
    const SpectrumCompliance& c = run.site->compliance;
    j["site"] = {{"method", run.site->method},
                 {"target", run.site->target.label()},
                 {"mean_over_target_min", c.min_ratio},
                 {"mean_over_target_max", c.max_ratio},
                 {"passes_90_percent_rule", c.passes_90},
                 {"mean_pga_at_least_design", c.mean_pga_mps2 >= c.design_pga_mps2}};
    // A set of pairs: the figures above are the first components', these the second's.
    if (run.site->second_compliance) {
      const SpectrumCompliance& c2 = *run.site->second_compliance;
      j["site"]["second_components"] = {{"mean_over_target_min", c2.min_ratio},
                                        {"mean_over_target_max", c2.max_ratio},
                                        {"passes_90_percent_rule", c2.passes_90},
                                        {"mean_pga_at_least_design", c2.mean_pga_mps2 >= c2.design_pga_mps2}};
    }
  } else {
    j["site"] = nullptr;
  }
  j["floors"] = ordered_json::array();
  for (const FloorCheck& f : run.floors) {
    j["floors"].push_back({{"motion", f.motion},
                           {"ground_pga_g", f.ground_pga_mps2 / run.gravity_mps2},
                           {"floor_pfa_g", f.floor_pfa_mps2 / run.gravity_mps2},
                           {"amplification", f.amplification},
                           {"demand_ratio", f.demand_ratio},
                           {"code_demand_ratio", code_demand_ratio(f)},
                           {"code_above_safeguard_limit",
                            std::isfinite(r.safeguard_limit_ratio) && code_demand_ratio(f) > r.safeguard_limit_ratio}});
  }
  return j;
}

ConservationRecordText conservation_record_text(const RecommendSpec& spec, const Recommendation& r,
                                                const RunRecord& run) {
  const ordered_json rec = conservation_record_json(spec, r, run);
  ConservationRecordText t;
  if (run.typed.is_object() && run.typed.contains("description") && run.typed["description"].is_string()) {
    t.description = run.typed["description"].get<std::string>();
  }
  if (rec["object"].is_object()) {
    for (const auto& [k, v] : rec["object"].items()) t.object.emplace_back(k, v.dump());
  }
  if (!rec["clearance"].is_null()) t.clearance = rec["clearance"].dump();
  t.criterion = rec["criterion"].dump();
  t.provenance = {rec["plinth_version"].get<std::string>(), rec["plinth_commit"].get<std::string>(),
                  rec["date"].get<std::string>()};
  return t;
}

}  // namespace plinth::cli

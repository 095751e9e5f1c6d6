#include "plinth/spec/recommend_json.hpp"

#include <cmath>

#include "plinth/spec/result_json.hpp"
#include "plinth/spec/spec.hpp"

namespace plinth::cli {

using nlohmann::ordered_json;

namespace {

// Bounds outside the search range are strings, so that a reader cannot mistake them for values.
ordered_json bound_json(double x) {
  if (x == INFINITY) return "above_range";
  if (x == -INFINITY) return "below_range";
  if (std::isnan(x)) return nullptr;
  return x;
}

template <class T>
ordered_json optional_json(const std::optional<T>& x) {
  return x ? ordered_json(*x) : ordered_json(nullptr);
}

ordered_json window_bound_json(const RecommendSpec& spec, const WindowBound& b, bool feasible) {
  ordered_json j;
  j["mu_s"] = number_or_null(b.mu_s);
  j["motion"] = b.motion >= 0 ? ordered_json(spec.problem.motions[static_cast<std::size_t>(b.motion)].name)
                              : ordered_json(nullptr);
  j["limit"] = b.limit == Limit::None ? ordered_json(nullptr) : ordered_json(to_string(b.limit));
  if (feasible) {
    j["confirmed"] = b.confirmed;
    j["inside_mu_s"] = b.inside_mu_s;
    j["outside_mu_s"] = b.outside_mu_s;
  }
  return j;
}

ordered_json friction_window_json(const RecommendSpec& spec, const FrictionWindow& w) {
  auto motion = [&](int i) {
    return i >= 0 ? ordered_json(spec.problem.motions[static_cast<std::size_t>(i)].name) : ordered_json(nullptr);
  };
  return {{"feasible", w.feasible},
          {"mu_s_window", w.feasible ? ordered_json::array({w.mu_lo, w.mu_hi}) : ordered_json(nullptr)},
          {"lower", {{"motion", motion(w.lower_motion)}, {"limit", w.feasible ? ordered_json(to_string(w.lower_limit)) : nullptr}}},
          {"upper", {{"motion", motion(w.upper_motion)}, {"limit", w.feasible ? ordered_json(to_string(w.upper_limit)) : nullptr}}}};
}

}  // namespace

ordered_json recommendation_json(const RecommendSpec& spec, const Recommendation& r, const RecommendationText& text) {
  const RecommendProblem& p = spec.problem;
  ordered_json j;
  j["feasible"] = r.feasible();
  j["recommended_mu_s"] = number_or_null(r.recommended_mu_s);
  j["reference_mu_s"] = number_or_null(r.reference_mu_s);
  j["mu_s_window"] = r.feasible() ? ordered_json::array({r.mu_lo, r.mu_hi}) : ordered_json(nullptr);
  j["margins"] = {{"upper", number_or_null(r.margin_upper)}, {"lower", number_or_null(r.margin_lower)}};
  j["message"] = text.message;
  j["criterion"] = r.criterion;
  j["warnings"] = ordered_json::array();
  for (const auto& w : r.warnings) {
    j["warnings"].push_back(
        {{"code", w.code},
         {"message", w.message},
         {"motion", w.motion >= 0 ? ordered_json(p.motions[static_cast<std::size_t>(w.motion)].name) : ordered_json(nullptr)},
         {"field", w.field.empty() ? ordered_json(nullptr) : ordered_json(w.field)}});
  }
  j["safeguard"] = {{"applied", r.uplift_criterion == UpliftCriterion::Safeguard},
                    {"safety_factor", r.safeguard.safety_factor},
                    {"footprint_loss", r.safeguard.footprint_loss_m},
                    {"footprint_loss_fraction", r.safeguard.footprint_loss_fraction},
                    {"effective_half_width", effective_half_width(p.body, r.safeguard)},
                    {"limit_demand_ratio", number_or_null(r.safeguard_limit_ratio)}};
  j["rigid_window"] = friction_window_json(spec, r.rigid_window);
  j["rigid_window"]["note"] = "best case: a perfectly flat, rigid contact";
  j["placement"] = r.placement.empty() ? ordered_json(nullptr) : ordered_json(r.placement);
  j["robust"] = r.feasible() ? ordered_json(r.robust) : ordered_json(nullptr);
  j["failing_rows"] = r.failing_rows;
  j["governing"] = {{"lower", window_bound_json(spec, r.lower, r.feasible())},
                    {"upper", window_bound_json(spec, r.upper, r.feasible())}};
  j["reason"] = r.feasible() ? ordered_json(nullptr) : ordered_json(text.reason);
  j["remedies"] = text.remedies;
  j["clearance_needed"] = optional_json(r.clearance_needed_m);
  j["clearance_needed_sides"] = r.clearance_needed_m ? ordered_json{{"left", *r.clearance_needed_left_m},
                                                                    {"right", *r.clearance_needed_right_m}}
                                                     : ordered_json(nullptr);
  j["best_mu_s"] = optional_json(r.best_mu_s);
  j["base_plate_half_width"] = optional_json(r.base_plate_half_width_m);
  if (r.safeguard_plate) {
    const SafeguardPlate& sp = *r.safeguard_plate;
    j["safeguard_plate"] = {{"half_width", sp.half_width_m},
                            {"total_width", 2 * sp.half_width_m},
                            {"nominal_half_width", sp.nominal_half_width_m},
                            {"motion", p.motions[static_cast<std::size_t>(sp.motion)].name},
                            {"demand_ratio", sp.demand_ratio},
                            {"demand_margin", sp.demand_margin},
                            {"window", friction_window_json(spec, sp.window)},
                            {"recommended_mu_s", number_or_null(sp.recommended_mu_s)}};
  } else {
    j["safeguard_plate"] = nullptr;
  }
  if (r.base_plate) {
    const PlateDesign& d = *r.base_plate;
    j["base_plate"] = {{"half_width", d.half_width_m},
                       {"total_width", 2 * d.half_width_m},
                       {"search_range", {d.lower_m, d.upper_m}},
                       {"narrowest_feasible_half_width", d.narrowest_feasible_half_width_m},
                       {"tolerance", d.tol_m},
                       {"windows_evaluated", d.windows_evaluated},
                       {"set_by_enlarged_criterion", d.set_by_enlarged_criterion},
                       {"objective",
                        {{"value", d.objective},
                         {"margin", d.margin},
                         {"plate_cost", d.cost},
                         {"cost_weight", d.cost_weight},
                         {"normalised_width", d.normalised_width}}}};
  } else {
    j["base_plate"] = nullptr;
  }
  j["pads"] = ordered_json::array();
  for (const auto& pad : r.pads) {
    j["pads"].push_back({{"name", pad.name}, {"mu_s_min", pad.mu_s_min}, {"mu_s_max", pad.mu_s_max}, {"source", pad.source}});
  }
  j["pads_ranked"] = ordered_json::array();
  for (const auto& rp : r.pads_ranked) {
    j["pads_ranked"].push_back({{"name", rp.pad.name},
                                {"mu_s_min", rp.pad.mu_s_min},
                                {"mu_s_max", rp.pad.mu_s_max},
                                {"fits", rp.fits},
                                {"overlap_fraction", rp.overlap_fraction},
                                {"gap", rp.gap},
                                {"source", rp.pad.source}});
  }
  if (r.acceptance_test) {
    const AcceptanceTest& t = *r.acceptance_test;
    j["acceptance_test"] = {{"method", "tilting_plane"},
                            {"mu_s_window", {t.mu_lo, t.mu_hi}},
                            {"angle_deg", {t.angle_lo_deg, t.angle_hi_deg}},
                            {"repeats", t.repeats},
                            {"max_scatter", t.scatter},
                            {"on_base_plate", t.on_base_plate}};
  } else {
    j["acceptance_test"] = nullptr;
  }
  j["per_motion"] = ordered_json::array();
  for (const auto& m : r.per_motion) {
    ordered_json e;
    e["name"] = m.name;
    e["pga"] = m.pga_mps2;
    e["pga_g"] = m.pga_mps2 / spec.options.simulation.gravity_mps2;  // in the run's g
    e["demand_ratio"] = number_or_null(m.demand_ratio);
    e["rock_bound"] = bound_json(m.rock_bound);
    e["rock_limit"] = m.rock_limit == Limit::None ? ordered_json(nullptr) : ordered_json(to_string(m.rock_limit));
    e["rigid_rock_bound"] = bound_json(m.rigid_rock_bound);
    e["above_safeguard_limit"] = m.above_safeguard_limit;
    e["slide_bound"] = bound_json(m.slide_bound);
    e["harmonic"] = m.harmonic;
    e["enlarged_uplift"] = optional_json(m.enlarged_uplift);
    if (m.orientation_deg) {  // orientation runs: the worst orientation and axis (docs/recommend.md)
      e["orientation_deg"] = *m.orientation_deg;
      e["axis"] = m.axis;
      e["axis_demand_ratio"] = number_or_null(m.axis_demand_ratio);
    }
    {
      e["rigid_uplift_at_reference"] = m.rigid_uplift_at_reference;
      e["criteria_agree"] = optional_json(m.criteria_agree);
      const MotionCheck& c = m.at_reference;
      e["at_reference"] = {{"mu_s", r.reference_mu_s},
                           {"mode_reached", reached_text(c)},
                             {"max_slide", c.max_slide_m},
                             {"max_slide_sides", {{"left", c.max_slide_left_m}, {"right", c.max_slide_right_m}}},
                             {"max_theta_over_alpha", c.max_theta_over_alpha},
                             {"peak_abs_acceleration", c.peak_abs_acceleration_mps2},
                             {"passes", c.passes}};
    }
    j["per_motion"].push_back(std::move(e));
  }
  if (r.orientations) {
    const OrientationSummary& o = *r.orientations;
    j["orientations"] = {{"psi_deg", o.psi_deg},          {"swept", o.swept},
                         {"two_profiles", o.two_profiles}, {"cases", o.cases},
                         {"screened_at_rest", o.screened_at_rest}, {"screened_by_rank", o.screened_by_rank},
                         {"probed", o.probed},               {"added_by_probe", o.added_by_probe},
                         {"simulated", o.simulated},         {"same_as_width", o.same_as_width}};
  }
  j["sensitivity"] = ordered_json::array();
  for (const auto& s : r.sensitivity) {
    j["sensitivity"].push_back({{"input", s.input},
                                {"change", s.change},
                                {"feasible", s.feasible},
                                {"mu_lo", number_or_null(s.mu_lo)},
                                {"mu_hi", number_or_null(s.mu_hi)},
                                {"upper_limit", s.feasible ? ordered_json(to_string(s.upper_limit)) : ordered_json(nullptr)},
                                {"contains_recommendation", s.contains_recommendation}});
  }
  j["problem"] = {{"clearance", {{"left", p.clearance_left_m}, {"right", p.clearance_right_m}}},
                  {"mu_s_search", {p.mu_s_min, p.mu_s_max}},
                  {"scatter", p.pad.mu_s_scatter},
                  {"mu_k_ratio", {p.pad.mu_k_ratio_min, p.pad.mu_k_ratio_max}},
                  {"restitution", p.pad.restitution_min
                                      ? ordered_json::array({*p.pad.restitution_min, *p.pad.restitution_max})
                                      : ordered_json("housner")},
                  {"required_fraction", p.required_fraction},
                  {"required_motions", r.required_motions},
                  {"motions", p.motions.size()},
                  {"rocking_limit", p.limits.max_theta_over_alpha ? ordered_json(*p.limits.max_theta_over_alpha)
                                                                  : ordered_json("no_uplift")},
                  {"max_acceleration", optional_json(p.limits.max_abs_acceleration_mps2)},
                  {"enlarged_slide_rock", p.limits.enlarged_slide_rock},
                  {"base_plate", p.base_plate ? ordered_json{{"min_half_width", p.base_plate->min_half_width_m},
                                                             {"max_half_width", p.base_plate->max_half_width_m},
                                                             {"cost_weight", p.base_plate->cost_weight}}
                                              : ordered_json(nullptr)}};
  j["tolerances"] = {{"mu_tol", r.mu_tol},
                     {"rtol", r.tolerances.rtol},
                     {"atol", r.tolerances.atol},
                     {"event_tol", r.tolerances.event_tol_s},
                     {"zeno_tail", r.tolerances.zeno_tail_s},
                     {"scan_points", spec.options.scan_points},
                     {"base_plate_tol", spec.options.base_plate_tol_m},
                     {"base_plate_points", spec.options.base_plate_points},
                     {"polish", spec.options.polish == BoundPolish::NloptDirect ? "nlopt_direct" : "bisection"}};
  j["simulations"] = r.simulations;
  j["numerical_failures"] = r.numerical_failures;
  j["wall_time"] = r.wall_time_s;
  return j;
}

std::string per_motion_csv(const Recommendation& r, double gravity_mps2) {
  const double g = gravity_mps2;  // the run's g, as the JSON's pga_g
  std::string out =
      "motion,pga_g,demand_ratio,above_safeguard_limit,rock_bound_mu_s,rock_limit,rigid_rock_bound_mu_s,"
      "slide_bound_mu_s,harmonic,reference_mu_s,mode_at_reference,max_slide_m,max_slide_left_m,max_slide_right_m,"
      "max_theta_over_alpha,peak_abs_acceleration_g,passes\n";
  for (const MotionOutcome& m : r.per_motion) {
    const MotionCheck& c = m.at_reference;
    out += csv_field(m.name) + ',' + json_fields::num(m.pga_mps2 / g) + ',' + json_fields::num(m.demand_ratio) + ',' +
           (m.above_safeguard_limit ? "true" : "false") + ',' + json_fields::num(m.rock_bound) + ',' + csv_field(to_string(m.rock_limit)) +
           ',' + json_fields::num(m.rigid_rock_bound) + ',' + json_fields::num(m.slide_bound) + ',' + (m.harmonic ? "true" : "false") +
           ',' + json_fields::num(r.reference_mu_s) + ',' + csv_field(reached_text(c)) + ',' + json_fields::num(c.max_slide_m) + ',' +
           json_fields::num(c.max_slide_left_m) + ',' + json_fields::num(c.max_slide_right_m) + ',' +
           json_fields::num(c.max_theta_over_alpha) + ',' + json_fields::num(c.peak_abs_acceleration_mps2 / g) + ',' +
           (c.passes ? "true" : "false") + '\n';
  }
  return out;
}

}  // namespace plinth::cli

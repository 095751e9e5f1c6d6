// The warnings of a recommendation (docs/recommend.md "Warnings"): what a user must know before
// acting on the answer, each with a stable code. A pure function of the problem and the result.
#include <cmath>
#include <sstream>

#include "plinth/optimizer/recommend.hpp"
#include "recommend_format.hpp"

namespace plinth {
namespace {

using detail::fmt;

// Above these an input more likely carries a unit slip than describes a freestanding object on a
// pad: 10 m (a statue of 170 m is 170 cm typed as m), 2 g (the strongest recorded floor and
// ground motions are of that order), and a clearance taller than the object itself.
constexpr double kLargestPlausibleDimensionM = 10.0;
constexpr double kLargestPlausiblePgaG = 2.0;

}  // namespace

std::vector<RecommendWarning> recommend_warnings(const RecommendProblem& p, const RecommendOptions& o,
                                                 const Recommendation& r) {
  std::vector<RecommendWarning> out;
  auto add = [&](std::string code, std::string message, int motion, std::string field) {
    out.push_back({std::move(code), std::move(message), motion, std::move(field)});
  };
  const RigidBody& b = p.body;
  const double width = b.half_width_left_m + b.half_width_right_m;
  const double height = b.top_height_m > 0 ? b.top_height_m : 2 * b.cg_height_m;
  if (std::max(width, height) > kLargestPlausibleDimensionM) {
    add("dimensions_look_like_cm",
        "the object is " + fmt(width) + " m wide and " + fmt(height) + " m tall: dimensions are in metres (" +
            fmt(width / 100) + " x " + fmt(height / 100) + " m if these were centimetres)",
        -1, "object");
  }
  for (std::size_t i = 0; i < p.motions.size(); ++i) {
    double pga = 0.0;
    for (double a : p.motions[i].accel_h_mps2) pga = std::max(pga, std::abs(a));
    const double pga_g = pga / o.simulation.gravity_mps2;
    if (pga_g > kLargestPlausiblePgaG) {
      add("pga_above_2g",
          "motion " + p.motions[i].name + " has a PGA of " + fmt(pga_g) +
              " g: check its units (a record in cm/s2 or m/s2 read as g?)",
          static_cast<int>(i), "motions");
    }
  }
  if (std::max(p.clearance_left_m, p.clearance_right_m) > height) {
    add("clearance_exceeds_height",
        "the clearance " + fmt(std::max(p.clearance_left_m, p.clearance_right_m)) + " m is larger than the object's height " +
            fmt(height) + " m: the clearance is the room to slide before the edge, in metres",
        -1, "clearance");
  }
  if (p.criterion == UpliftCriterion::Rigid) {
    add("rigid_criterion",
        "the answer rests on the rigid model alone (criterion \"rigid\"): the best case of a perfectly flat, rigid "
        "contact; real objects have rocked at a demand ratio of 1.02 b/h where it predicts no uplift",
        -1, "criterion");
  }
  for (std::size_t i = 0; i < r.per_motion.size(); ++i) {
    const MotionOutcome& m = r.per_motion[i];
    if (!m.above_safeguard_limit) continue;
    std::string rigid = std::isfinite(m.rigid_rock_bound) && m.rigid_rock_bound > 0
                            ? "the rigid model lets it through up to mu_s = " + fmt(m.rigid_rock_bound)
                        : m.rigid_rock_bound == INFINITY ? "the rigid model lets it through at every friction searched"
                                                         : "the rigid model also lifts it at every friction";
    add("above_safeguard_limit",
        "motion " + m.name + " has demand ratio " + fmt(m.demand_ratio) + ", above the safeguard limit b_eff / (FS h) = " +
            fmt(r.safeguard_limit_ratio) + "; " + rigid +
            (p.criterion == UpliftCriterion::Safeguard ? "; the safeguard criterion takes it to rock at any friction"
                                                       : "; the rigid criterion in use ignores this"),
        static_cast<int>(i), "per_motion");
  }
  for (const auto& row : r.sensitivity) {
    if (!r.feasible() || row.contains_recommendation) continue;
    std::ostringstream os;
    os << row.input << (row.change >= 0 ? "+" : "") << row.change;
    add("outside_sensitivity_window",
        "the recommendation mu_s = " + fmt(r.recommended_mu_s) + " is outside the window of the sensitivity row " +
            os.str() + (row.feasible ? " (" + fmt(row.mu_lo) + " to " + fmt(row.mu_hi) + ")" : " (no window at all)"),
        -1, "sensitivity");
  }
  if (r.feasible() && r.mu_hi - r.mu_lo < 2 * p.pad.mu_s_scatter * r.recommended_mu_s) {
    add("narrow_window",
        "the window " + fmt(r.mu_lo) + " to " + fmt(r.mu_hi) + " is narrower than twice the pad scatter (+-" +
            fmt(100 * p.pad.mu_s_scatter, 2) + " % of mu_s): a pad must be measured, not taken from a catalogue",
        -1, "mu_s_window");
  }
  if (r.feasible() && r.placement.find("search_bound") != std::string::npos) {
    add("recommendation_set_by_search_bound",
        "nothing caps the friction from above and the rule's point lies beyond pad.mu_s.max = " + fmt(p.mu_s_max) +
            ": the recommendation depends on the search range; widen it",
        -1, "pad.mu_s");
  } else if (r.feasible() && r.lower.limit == Limit::SearchBound && r.upper.limit == Limit::SearchBound) {
    add("recommendation_set_by_search_bound",
        "no limit bounds the friction inside the search range (any pad in " + fmt(p.mu_s_min) + " to " + fmt(p.mu_s_max) +
            " works): the value given is the rule applied to pad.mu_s.min",
        -1, "pad.mu_s");
  }
  if (r.numerical_failures > 0) {
    add("numerical_failures",
        std::to_string(r.numerical_failures) +
            " simulations ended in a numerical failure or at the event cap and were counted as breaking a limit",
        -1, "numerical_failures");
  }
  return out;
}

}  // namespace plinth

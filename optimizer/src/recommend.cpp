#include "plinth/optimizer/recommend.hpp"

// recommend(): the orchestration. Each question has its own file: the bounds of each motion
// (recommend_bounds.cpp), the window (recommend_window.cpp, a pure function), the direct checks
// (recommend_checks.cpp), the base plate (recommend_plate.cpp), the sensitivity table
// (recommend_sensitivity.cpp), the diagnosis when infeasible (recommend_diagnosis.cpp), and,
// as before, the orientations, pads, warnings and the boundary search (recommend_orient.cpp,
// recommend_pads.cpp, recommend_warnings.cpp, recommend_search.cpp).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "recommend_bounds.hpp"
#include "recommend_diagnosis.hpp"
#include "recommend_format.hpp"
#include "recommend_orient.hpp"
#include "recommend_sensitivity.hpp"

namespace plinth {

using detail::fmt;

double effective_half_width(const RigidBody& body, const SafeguardCriterion& sg) {
  return std::min(body.half_width_left_m, body.half_width_right_m) * (1 - sg.footprint_loss_fraction) -
         sg.footprint_loss_m;
}

double safeguard_limit_ratio(const RigidBody& body, const SafeguardCriterion& sg) {
  return std::max(0.0, effective_half_width(body, sg)) / (sg.safety_factor * body.cg_height_m);
}

double safeguard_plate_half_width(const RigidBody& body, const SafeguardCriterion& sg, double demand_ratio) {
  return (sg.safety_factor * demand_ratio * body.cg_height_m + sg.footprint_loss_m) / (1 - sg.footprint_loss_fraction);
}

RigidBody on_base_plate(const RigidBody& body, double half_width_m) {
  RigidBody b = body;
  b.half_width_left_m = std::max(body.half_width_left_m, half_width_m);
  b.half_width_right_m = std::max(body.half_width_right_m, half_width_m);
  return b;
}

void validate(const RecommendProblem& p, const RecommendOptions& o) {
  auto bad = [](const std::string& field, const std::string& what) { throw std::invalid_argument(field + ": " + what); };
  using namespace recommend_ranges;
  const auto in_range = [&](double x, const Range& r, const std::string& field) {
    if (!r.contains(x)) bad(field, "must be in " + r.text());
  };
  validate(p.body);
  if (p.motions.empty()) bad("motions", "at least one motion is needed");
  for (const auto& m : p.motions) validate(m);
  if (!p.harmonic.empty() && p.harmonic.size() != p.motions.size()) bad("harmonic", "one flag per motion, or none");
  if (!(p.clearance_left_m >= 0) || !(p.clearance_right_m >= 0) || !std::isfinite(p.clearance_left_m) ||
      !std::isfinite(p.clearance_right_m)) {
    bad("clearance", "must be finite and >= 0");
  }
  if (!(p.mu_s_min > 0) || !(p.mu_s_max > p.mu_s_min) || !std::isfinite(p.mu_s_max)) {
    bad("pad.mu_s", "search bounds must satisfy 0 < min < max (finite)");
  }
  in_range(p.required_fraction, kRequiredFraction, "pad.requirement");
  const auto& u = p.pad;
  in_range(u.mu_s_scatter, kScatter, "pad.scatter");
  if (!(u.mu_k_ratio_min > 0 && u.mu_k_ratio_min <= u.mu_k_ratio_max && u.mu_k_ratio_max <= 1)) {
    bad("pad.mu_k_ratio", "must satisfy 0 < min <= max <= 1");
  }
  if (u.restitution_min.has_value() != u.restitution_max.has_value()) bad("pad.restitution", "give both ends");
  if (u.restitution_min && !(*u.restitution_min >= 0 && *u.restitution_min <= *u.restitution_max && *u.restitution_max <= 1)) {
    bad("pad.restitution", "must satisfy 0 <= min <= max <= 1");
  }
  if (p.limits.max_theta_over_alpha) in_range(*p.limits.max_theta_over_alpha, kMaxThetaOverAlpha, "limits.max_theta_over_alpha");
  if (p.limits.max_abs_acceleration_mps2 && !(*p.limits.max_abs_acceleration_mps2 > 0)) {
    bad("limits.max_acceleration", "must be positive");
  }
  if (p.base_plate) {
    const auto& bp = *p.base_plate;
    if (!(bp.min_half_width_m > 0 && bp.max_half_width_m > bp.min_half_width_m && std::isfinite(bp.max_half_width_m))) {
      bad("base_plate", "half-width bounds must satisfy 0 < min < max");
    }
    if (!(bp.cost_weight >= 0)) bad("base_plate.cost_weight", "must be >= 0");
  }
  for (const auto& pad : p.catalogue) {
    if (!(pad.mu_s_min > 0 && pad.mu_s_min <= pad.mu_s_max)) bad("catalogue." + pad.name, "needs 0 < mu_s_min <= mu_s_max");
  }
  const SafeguardCriterion& sg = p.safeguard;
  in_range(sg.safety_factor, kSafetyFactor, "criterion.safety_factor");
  if (!(sg.footprint_loss_m >= 0) || !std::isfinite(sg.footprint_loss_m)) bad("criterion.footprint_loss", "must be >= 0 (m)");
  in_range(sg.footprint_loss_fraction, kFootprintLossFraction, "criterion.footprint_loss.fraction");
  if (p.criterion == UpliftCriterion::Safeguard && !(effective_half_width(p.body, sg) > 0)) {
    bad("criterion.footprint_loss", "leaves no footprint: it must be smaller than the narrower half-width " +
                                        fmt(std::min(p.body.half_width_left_m, p.body.half_width_right_m)) + " m");
  }
  in_range(o.scan_points, kScanPoints, "options.scan_points");
  in_range(o.uncapped_lower_margin, kUncappedLowerMargin, "options.uncapped_lower_margin");
  in_range(o.mu_tol, kMuTol, "options.mu_tol");
  in_range(o.polish_max_evaluations, kPolishMaxEvaluations, "options.polish_max_evaluations");
  in_range(o.sensitivity_step, kSensitivityStep, "options.sensitivity_step");
  in_range(o.sensitivity_band, kSensitivityBand, "options.sensitivity_band");
  in_range(o.curve_points, kCurvePoints, "options.curve_points");
  in_range(o.base_plate_tol_m, kBasePlateTol, "options.base_plate_tol");
  in_range(o.base_plate_points, kBasePlatePoints, "options.base_plate_points");
  validate(o.simulation);
}

namespace detail {

std::vector<MotionCheck> checks_at(const RecommendProblem& problem, const RecommendOptions& options, double mu_s,
                                   std::vector<bool>* rigid_uplift, long* simulations) {
  Recommender rc(problem, options);
  const Scene scene = scene_of(problem);
  const std::size_t n = problem.motions.size();
  std::vector<MotionCheck> checks(n);
  std::vector<SimulationResult> rock(n);
  detail::parallel_for(n, options.threads, [&](std::size_t i) { checks[i] = rc.check(scene, i, mu_s, &rock[i]); });
  rigid_uplift->assign(n, false);
  for (std::size_t i = 0; i < n; ++i) (*rigid_uplift)[i] = !std::isnan(rock[i].first_uplift_time_s);
  *simulations += rc.simulations();
  return checks;
}

}  // namespace detail

namespace {

using detail::MotionBounds;
using detail::Window;

// What the sentence of a feasible recommendation says that the rest of the result does not.
void diagnose_window(const RecommendOptions& options, const Window& w, Recommendation& out, int motions) {
  RecommendDiagnosis& d = out.diagnosis;
  d.closure = Closure::Window;
  d.upper = MotionRef{w.hi_motion};
  d.upper_limit = w.hi_limit;
  d.lower = MotionRef{w.lo_motion};
  d.motions = motions;  // the motions the requirement counts (an oriented run's pairs)
  d.required_motions = out.required_motions;
  d.safeguard_limit_ratio = out.safeguard_limit_ratio;
  d.sensitivity_step = options.sensitivity ? options.sensitivity_step : 0.0;
}

// The nominal per-motion outcomes (demand ratios, bounds, eq. 3.2) before the re-simulation at the
// reference friction. Returns whether eq. 3.2 closed a harmonic motion; *closed_by_safeguard
// counts the motions above the safeguard limit, demand[i] their D.
bool motion_outcomes(const detail::Recommender& rc, const RecommendProblem& problem, const RecommendOptions& options,
                     const detail::Scene& scene, const std::vector<MotionBounds>& bs, Recommendation& out,
                     std::vector<double>& demand, int* closed_by_safeguard) {
  const std::size_t n = problem.motions.size();
  const bool safeguard = problem.criterion == UpliftCriterion::Safeguard;
  out.per_motion.resize(n);
  demand.assign(n, 0.0);
  std::vector<bool> above(n, false);
  bool enlarged_changed = false;
  for (std::size_t i = 0; i < n; ++i) {
    MotionOutcome& mo = out.per_motion[i];
    mo.name = problem.motions[i].name;
    for (double a : problem.motions[i].accel_h_mps2) mo.pga_mps2 = std::max(mo.pga_mps2, std::abs(a));
    mo.demand_ratio = demand[i] = peak_demand_ratio(problem.motions[i], options.simulation.gravity_mps2);
    // Each case against its own profile's limit (out's is the narrower profile's).
    mo.above_safeguard_limit = mo.demand_ratio > safeguard_limit_ratio(scene.body_of(i), problem.safeguard);
    above[i] = safeguard && mo.above_safeguard_limit;
    mo.rock_bound = bs[i].rock_ok;
    mo.rigid_rock_bound = bs[i].rigid_rock_ok;
    mo.slide_bound = bs[i].slide_ok;
    mo.rock_limit = bs[i].rock_limit;
    mo.harmonic = rc.is_harmonic(i);
    if (mo.harmonic) {
      mo.enlarged_uplift = rc.enlarged_uplift(scene, i);
      if (problem.limits.enlarged_slide_rock && *mo.enlarged_uplift) enlarged_changed = true;
    }
  }
  *closed_by_safeguard = rc.failing_motions(above);  // a group's cases count once
  return enlarged_changed;
}

// Where every motion is re-simulated: the recommendation; when infeasible the best friction, or
// the rigid window's point when the safeguard criterion closed it, else mu_s_min.
double reference_friction(const RecommendProblem& problem, const RecommendOptions& options, const Recommendation& out) {
  if (out.feasible()) return out.recommended_mu_s;
  if (out.best_mu_s) return *out.best_mu_s;
  if (out.safeguard_plate && out.rigid_window.feasible) {
    return detail::place_in(out.rigid_window.mu_lo, out.rigid_window.mu_hi, out.rigid_window.upper_motion >= 0,
                            options.uncapped_lower_margin).first;
  }
  return problem.mu_s_min;
}

}  // namespace

Recommendation recommend(const RecommendProblem& problem, const RecommendOptions& options) {
  validate(problem, options);
  // Two horizontal components or two footprint axes: planar problems per axis (recommend_orient.cpp).
  if (detail::needs_orientations(problem)) return detail::recommend_oriented(problem, options);
  return detail::recommend_planar(problem, options, nullptr);
}

Recommendation detail::recommend_planar(const RecommendProblem& problem, const RecommendOptions& options,
                                        const MotionGroups* groups) {
  const auto t0 = std::chrono::steady_clock::now();
  detail::Recommender rc(problem, options, groups);
  detail::Scene scene = detail::scene_of(problem, groups);
  const std::size_t n = problem.motions.size();
  const bool safeguard = problem.criterion == UpliftCriterion::Safeguard;

  Recommendation out;
  out.mu_tol = options.mu_tol;
  out.required_motions = rc.motion_count() - rc.allowed_failures();
  out.uplift_criterion = problem.criterion;
  out.safeguard = problem.safeguard;

  // With a base plate the plate half-width is chosen first (with its window); everything below
  // (confirmation, re-simulation, sensitivity, curves) is then for the object on that plate.
  std::vector<MotionBounds> bs;
  Window w;
  int plate_windows = 0;
  if (problem.base_plate) {
    if (auto design = rc.design_plate(scene, &plate_windows)) {
      scene = detail::on_base_plate(scene, design->second.half_width_m);
      bs = std::move(design->first.bounds);
      w = design->first.w;
      out.base_plate = design->second;
      out.base_plate_half_width_m = design->second.half_width_m;
      // The plate search skips the rigid bounds of closed motions; the rigid window needs them.
      detail::parallel_for(n, options.threads, [&](std::size_t i) {
        if (std::isnan(bs[i].rigid_rock_ok)) bs[i] = rc.bounds(scene, i, nullptr, true);
      });
    }
  }
  if (!out.base_plate) {
    bs = rc.all_bounds(scene, nullptr, nullptr, "bounds", true);
    w = rc.window(bs);
  }
  out.safeguard_limit_ratio = detail::safeguard_limit_ratio(scene, problem.safeguard);
  {
    std::vector<MotionBounds> rigid = bs;
    for (auto& b : rigid) {
      b.rock_ok = b.rigid_rock_ok;
      b.rock_limit = b.rigid_rock_limit;
    }
    out.rigid_window = detail::friction_window(rc.window(rigid));
  }

  std::vector<double> demand;
  int closed_by_safeguard = 0;
  bool enlarged_changed = motion_outcomes(rc, problem, options, scene, bs, out, demand, &closed_by_safeguard);
  // With a plate, eq. 3.2 may have ruled out the narrower plates though not the chosen one.
  if (out.base_plate && out.base_plate->set_by_enlarged_criterion) enlarged_changed = true;
  out.criterion = safeguard ? "safeguard" : enlarged_changed ? "enlarged_slide_rock" : "rigid";

  if (w.feasible) {
    out.termination = RecommendTermination::Feasible;
    out.mu_lo = w.lo;
    out.mu_hi = w.hi;
    std::tie(out.recommended_mu_s, out.placement) =
        detail::place_in(w.lo, w.hi, w.hi_motion >= 0, options.uncapped_lower_margin);
    rc.progress("confirm", 0.0);
    out.upper = rc.confirm(scene, w.hi, w.hi_motion, w.hi_limit, true);
    out.lower = rc.confirm(scene, w.lo, w.lo_motion, w.lo_limit, false);
    for (const auto& pad : problem.catalogue) {
      if (pad.purchasable && pad.mu_s_min >= w.lo && pad.mu_s_max <= w.hi) out.pads.push_back(pad);
    }
  } else if (safeguard && closed_by_safeguard > rc.allowed_failures()) {
    detail::diagnose_safeguard(rc, problem, options, scene, bs, demand, closed_by_safeguard, out);
  } else {
    detail::diagnose_empty_window(rc, problem, options, scene, bs, w, out);
  }

  if (options.sensitivity) out.sensitivity = detail::sensitivity_rows(rc, problem, options, scene, bs, w, out.base_plate);
  if (out.feasible()) {
    detail::place_robustly(problem, options, w, out);
    diagnose_window(options, w, out, rc.motion_count());
  }

  out.reference_mu_s = reference_friction(problem, options, out);
  {
    std::vector<MotionCheck> checks(n);
    std::vector<SimulationResult> rock_results(n);
    detail::parallel_for(n, options.threads, [&](std::size_t i) {
      checks[i] = rc.check(scene, i, out.reference_mu_s, &rock_results[i]);
    });
    for (std::size_t i = 0; i < n; ++i) {
      MotionOutcome& mo = out.per_motion[i];
      mo.at_reference = checks[i];
      mo.rigid_uplift_at_reference = !std::isnan(rock_results[i].first_uplift_time_s);
      if (mo.enlarged_uplift) mo.criteria_agree = (*mo.enlarged_uplift == mo.rigid_uplift_at_reference);
    }
  }

  if (options.curve_points > 0) out.curves = rc.curves(scene);

  // What to buy and how to check it: against the window, or the plate's when the object needs one.
  if (out.feasible()) {
    out.pads_ranked = rank_pads(problem.catalogue, out.mu_lo, out.mu_hi, out.reference_mu_s);
    out.acceptance_test = acceptance_test(out.mu_lo, out.mu_hi, problem.pad.mu_s_scatter);
  } else if (out.safeguard_plate && out.safeguard_plate->window.feasible) {
    const FrictionWindow& pw = out.safeguard_plate->window;
    out.pads_ranked = rank_pads(problem.catalogue, pw.mu_lo, pw.mu_hi, out.reference_mu_s);
    out.acceptance_test = acceptance_test(pw.mu_lo, pw.mu_hi, problem.pad.mu_s_scatter);
    out.acceptance_test->on_base_plate = true;
  } else {
    out.pads_ranked = rank_pads(problem.catalogue, NAN, NAN, out.reference_mu_s);
  }

  out.simulations = rc.simulations();
  out.numerical_failures = rc.numerical_failures();
  out.diagnosis.numerical_failures = out.numerical_failures;
  out.warnings = recommend_warnings(problem, options, out);
  out.tolerances.rtol = options.simulation.rtol;
  out.tolerances.atol = effective_atol(options.simulation);
  out.tolerances.event_tol_s = effective_event_tol(options.simulation);
  out.tolerances.zeno_tail_s = options.simulation.zeno_tail_s;
  out.tolerances.rocking = options.simulation.rocking;
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace plinth

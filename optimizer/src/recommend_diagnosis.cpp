#include "recommend_diagnosis.hpp"

#include <algorithm>
#include <cmath>

namespace plinth::detail {
namespace {

// The motions that must pass, by D: the (m+1)-th largest demand ratio is the one a plate must
// withstand when m motions may fail.
std::size_t governing_by_demand(const std::vector<double>& demand, int allowed_failures) {
  std::vector<std::size_t> order(demand.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return demand[a] > demand[b]; });
  return order[std::min(static_cast<std::size_t>(std::max(0, allowed_failures)), order.size() - 1)];
}

}  // namespace

void diagnose_safeguard(Recommender& rc, const RecommendProblem& problem, const RecommendOptions& options,
                        const Scene& scene, const std::vector<MotionBounds>& bs, const std::vector<double>& demand,
                        int closed_by_safeguard, Recommendation& out) {
  const std::size_t n = problem.motions.size();
  const double step = options.sensitivity ? options.sensitivity_step : 0.0;
  // Friction cannot help: the safeguard criterion lifts the object at any mu_s. The answer is
  // the plate (sized in closed form), a restraint, or an isolator.
  out.termination = RecommendTermination::Infeasible;
  const std::size_t gov = governing_by_demand(demand, rc.allowed_failures());
  const SafeguardCriterion& sg = problem.safeguard;
  out.upper.mu_s = problem.mu_s_min;
  out.upper.motion = static_cast<int>(gov);
  out.upper.limit = Limit::Safeguard;
  RecommendDiagnosis& d = out.diagnosis;
  d.closure = Closure::Safeguard;
  d.upper = MotionRef{out.upper.motion};
  d.upper_limit = Limit::Safeguard;
  d.motions = static_cast<int>(n);
  d.required_motions = out.required_motions;
  d.motions_above_safeguard = closed_by_safeguard;
  d.demand_ratio = demand[gov];
  d.safeguard_limit_ratio = out.safeguard_limit_ratio;
  d.effective_half_width_m = effective_half_width(problem.body, sg);
  d.safety_factor = sg.safety_factor;
  d.cg_height_m = problem.body.cg_height_m;
  if (out.rigid_window.feasible) d.rigid_window = std::pair{out.rigid_window.mu_lo, out.rigid_window.mu_hi};
  // No plate holds an object down whose base falls faster than g (D = inf).
  if (std::isfinite(demand[gov])) {
    SafeguardPlate sp;
    sp.motion = static_cast<int>(gov);
    sp.demand_ratio = demand[gov];
    sp.nominal_half_width_m = safeguard_plate_half_width(problem.body, sg, demand[gov]);
    // The same margin as the sensitivity rows: +step on the intensity (D) and on the size (h);
    // then up to the next base_plate_tol, a width one can cut (and never below the need).
    const double tol = options.base_plate_tol_m;
    double b = std::ceil(safeguard_plate_half_width(problem.body, sg, demand[gov] * (1 + step)) / tol) * tol;
    while (!(demand[gov] * (1 + step) <= safeguard_limit_ratio(on_base_plate(problem.body, b), sg))) b += tol;
    sp.half_width_m = b;
    const RigidBody plated = on_base_plate(problem.body, b);
    sp.demand_margin = effective_half_width(plated, sg) / plated.cg_height_m / demand[gov];
    Scene ps = scene;
    ps.body = plated;
    const Window pw = rc.window(rc.plate_bounds(scene, bs, ps));
    sp.window = friction_window(pw);
    if (pw.feasible) sp.recommended_mu_s = place_in(pw.lo, pw.hi, pw.hi_motion >= 0, options.uncapped_lower_margin).first;
    out.safeguard_plate = sp;
    out.base_plate_half_width_m = b;
    Remedy plate(RemedyKind::SafeguardPlate);
    plate.half_width_m = b;
    if (problem.base_plate && b > problem.base_plate->max_half_width_m) {
      plate.beyond_max_half_width_m = problem.base_plate->max_half_width_m;
    }
    plate.demand_margin = sp.demand_margin;
    plate.motion = MotionRef{sp.motion};
    plate.safety_factor = sg.safety_factor;
    plate.sizing_step = step;
    if (pw.feasible) {
      plate.mu_s = sp.recommended_mu_s;
      plate.mu_lo = pw.lo;
      plate.mu_hi = pw.hi;
    }
    d.remedies.push_back(plate);
  }
  d.remedies.push_back(Remedy(RemedyKind::Restraint));
  Remedy isolator(RemedyKind::Isolator);
  isolator.demand_ratio_limit = out.safeguard_limit_ratio;
  d.remedies.push_back(isolator);
}

void diagnose_empty_window(Recommender& rc, const RecommendProblem& problem, const RecommendOptions& options,
                           const Scene& scene, const std::vector<MotionBounds>& bs, const Window& w,
                           Recommendation& out) {
  const std::size_t n = problem.motions.size();
  out.termination = RecommendTermination::Infeasible;
  RecommendDiagnosis& d = out.diagnosis;
  d.motions = static_cast<int>(n);
  d.required_motions = out.required_motions;
  d.safeguard_limit_ratio = out.safeguard_limit_ratio;
  if (std::isnan(w.upper_only_hi)) {
    const int i = w.upper_only_motion;
    out.upper.mu_s = problem.mu_s_min;
    out.upper.motion = i;
    out.upper.limit = bs[static_cast<std::size_t>(i)].rock_limit;
    d.closure = Closure::UpperAtMinimum;
    d.mu_s = problem.mu_s_min;
    d.upper = MotionRef{i};
    d.upper_limit = out.upper.limit;
    d.remedies.push_back(Remedy(RemedyKind::WiderBase));
  } else {
    // The upper limits hold up to upper_only_hi; sliding is too large there.
    const double best = std::max(problem.mu_s_min, w.upper_only_hi);
    out.best_mu_s = best;
    std::vector<std::pair<double, double>> ex(n);
    detail::parallel_for(n, options.threads, [&](std::size_t i) { ex[i] = rc.worst_slide(scene, problem.motions[i], best); });
    // The m motions short of room by most may fail; the others must fit, so the clearance needed
    // on each side is the largest slide among them (with equal clearances: the (m+1)-th largest
    // max |x|). The one short by most among them governs.
    const std::size_t k = static_cast<std::size_t>(rc.allowed_failures());
    const double cr = problem.clearance_right_m, cl = problem.clearance_left_m;
    auto shortfall = [&](std::size_t i) { return std::max(ex[i].first - cr, ex[i].second - cl); };
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return shortfall(a) > shortfall(b); });
    double need_r = 0.0, need_l = 0.0;
    for (std::size_t r = std::min(k, n - 1); r < n; ++r) {
      need_r = std::max(need_r, ex[order[r]].first);
      need_l = std::max(need_l, ex[order[r]].second);
    }
    const std::size_t gov = order[std::min(k, n - 1)];
    const bool symmetric = cl == cr;
    const bool right_worse = ex[gov].first - cr >= ex[gov].second - cl;
    out.clearance_needed_m = std::max(need_r, need_l);
    out.clearance_needed_left_m = need_l;
    out.clearance_needed_right_m = need_r;
    out.upper.mu_s = best;
    out.upper.motion = w.upper_only_motion;
    out.upper.limit = w.upper_only_motion >= 0 ? bs[static_cast<std::size_t>(w.upper_only_motion)].rock_limit
                                               : Limit::SearchBound;
    out.lower.mu_s = best;
    out.lower.motion = static_cast<int>(gov);
    out.lower.limit = Limit::Clearance;
    d.closure = Closure::Clearance;
    d.mu_s = best;
    d.upper = MotionRef{out.upper.motion};
    d.upper_limit = out.upper.limit;
    d.lower = MotionRef{out.lower.motion};
    d.slide_m = right_worse ? ex[gov].first : ex[gov].second;
    d.clearance_m = right_worse ? cr : cl;
    d.side = symmetric ? SlideSide::Both : right_worse ? SlideSide::Right : SlideSide::Left;
    Remedy room(RemedyKind::Clearance);
    room.mu_s = best;
    room.clearance_m = *out.clearance_needed_m;
    room.clearance_left_m = need_l;
    room.clearance_right_m = need_r;
    d.remedies.push_back(room);
  }
  // The base plate that would open it: with the spec's base_plate the design search above found
  // none in its range; otherwise search up to 5x the current half-width.
  const double b0 = std::max(problem.body.half_width_left_m, problem.body.half_width_right_m);
  const double phi = problem.base_plate ? problem.base_plate->max_half_width_m : 5 * b0;
  const std::optional<double> plate =
      problem.base_plate ? std::nullopt : rc.plate_needed(scene, b0, phi);
  if (plate) out.base_plate_half_width_m = plate;
  Remedy wider(plate ? RemedyKind::BasePlate : RemedyKind::NoBasePlate);
  wider.half_width_m = plate ? *plate : phi;
  d.remedies.push_back(wider);
}

}  // namespace plinth::detail

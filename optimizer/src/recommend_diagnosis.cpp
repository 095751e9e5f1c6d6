#include "recommend_diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace plinth::detail {
namespace {

// The case of a motion (of several cases) where `value` is largest, the first on a tie.
std::size_t largest_of(const std::vector<std::size_t>& cases, const std::function<double(std::size_t)>& value) {
  std::size_t best = cases.front();
  for (std::size_t c : cases) {
    if (value(c) > value(best)) best = c;
  }
  return best;
}

// The motions that must pass, by the plate each needs (with one profile: by D): the (m+1)-th
// largest is the one a plate must withstand when m motions may fail (a motion of several cases:
// its largest). Returns the case.
std::size_t governing_by_need(const std::function<double(std::size_t)>& need, int allowed_failures,
                              const std::vector<std::vector<std::size_t>>& motions) {
  std::vector<std::size_t> order;  // each motion's case of largest need
  for (const auto& cases : motions) order.push_back(largest_of(cases, need));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return need(a) > need(b); });
  return order[std::min(static_cast<std::size_t>(std::max(0, allowed_failures)), order.size() - 1)];
}

}  // namespace

void diagnose_safeguard(Recommender& rc, const RecommendProblem& problem, const RecommendOptions& options,
                        const Scene& scene, const std::vector<MotionBounds>& bs, const std::vector<double>& demand,
                        int closed_by_safeguard, Recommendation& out) {
  const int n = rc.motion_count();
  const double step = options.sensitivity ? options.sensitivity_step : 0.0;
  // Friction cannot help: the safeguard criterion lifts the object at any mu_s. The answer is
  // the plate (sized in closed form), a restraint, or an isolator.
  out.termination = RecommendTermination::Infeasible;
  const SafeguardCriterion& sg = problem.safeguard;
  // Two profiles: a case's need is the plate that brings its own profile's limit up to its D.
  const std::size_t gov = governing_by_need(
      [&](std::size_t c) {
        return scene.depth_body ? safeguard_plate_half_width(scene.body_of(c), sg, demand[c]) : demand[c];
      },
      rc.allowed_failures(), rc.cases_of_motions());
  const RigidBody& body = scene.body_of(gov);  // the object's profile that the governing case runs on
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
  d.safeguard_limit_ratio = safeguard_limit_ratio(body, sg);  // the governing case's profile's
  d.effective_half_width_m = effective_half_width(body, sg);
  d.safety_factor = sg.safety_factor;
  d.cg_height_m = body.cg_height_m;
  if (out.rigid_window.feasible) d.rigid_window = std::pair{out.rigid_window.mu_lo, out.rigid_window.mu_hi};
  // No plate holds an object down whose base falls faster than g (D = inf).
  if (std::isfinite(demand[gov])) {
    SafeguardPlate sp;
    sp.motion = static_cast<int>(gov);
    sp.demand_ratio = demand[gov];
    sp.nominal_half_width_m = safeguard_plate_half_width(body, sg, demand[gov]);
    // The same margin as the sensitivity rows: +step on the intensity (D) and on the size (h);
    // then up to the next base_plate_tol, a width one can cut (and never below the need).
    const double tol = options.base_plate_tol_m;
    double b = std::ceil(safeguard_plate_half_width(body, sg, demand[gov] * (1 + step)) / tol) * tol;
    while (!(demand[gov] * (1 + step) <= safeguard_limit_ratio(on_base_plate(body, b), sg))) b += tol;
    sp.half_width_m = b;
    const RigidBody plated = on_base_plate(body, b);
    sp.demand_margin = effective_half_width(plated, sg) / plated.cg_height_m / demand[gov];
    const Scene ps = on_base_plate(scene, b);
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
  d.motions = rc.motion_count();  // the motions the requirement counts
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
    detail::parallel_for(n, options.threads, [&](std::size_t i) { ex[i] = rc.worst_slide(scene, i, best); });
    // The m motions short of room by most may fail; the others must fit, so the clearance needed
    // on each side is the largest slide among them (with equal clearances: the (m+1)-th largest
    // max |x|). The one short by most among them governs. A motion of several cases is short
    // by its worst case's shortfall and needs room for all of its cases.
    const std::size_t k = static_cast<std::size_t>(rc.allowed_failures());
    const double cr = problem.clearance_right_m, cl = problem.clearance_left_m;
    auto shortfall = [&](std::size_t i) { return std::max(ex[i].first - cr, ex[i].second - cl); };
    const std::vector<std::vector<std::size_t>> motions = rc.cases_of_motions();
    const std::size_t nm = motions.size();
    std::vector<std::size_t> worst(nm), order(nm);  // each motion's case short by most; motions by it
    for (std::size_t i = 0; i < nm; ++i) {
      worst[i] = largest_of(motions[i], shortfall);
      order[i] = i;
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return shortfall(worst[a]) > shortfall(worst[b]); });
    double need_r = 0.0, need_l = 0.0;
    for (std::size_t r = std::min(k, nm - 1); r < nm; ++r) {
      for (std::size_t c : motions[order[r]]) {
        need_r = std::max(need_r, ex[c].first);
        need_l = std::max(need_l, ex[c].second);
      }
    }
    const std::size_t gov = worst[order[std::min(k, nm - 1)]];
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
  // (Two profiles: from the narrower profile's wider half-width, as a square plate widens both.)
  double b0 = std::max(problem.body.half_width_left_m, problem.body.half_width_right_m);
  if (const auto& dp = scene.depth_body) b0 = std::min(b0, std::max(dp->half_width_left_m, dp->half_width_right_m));
  const double phi = problem.base_plate ? problem.base_plate->max_half_width_m : 5 * b0;
  const std::optional<double> plate =
      problem.base_plate ? std::nullopt : rc.plate_needed(scene, b0, phi);
  if (plate) out.base_plate_half_width_m = plate;
  Remedy wider(plate ? RemedyKind::BasePlate : RemedyKind::NoBasePlate);
  wider.half_width_m = plate ? *plate : phi;
  d.remedies.push_back(wider);
}

}  // namespace plinth::detail

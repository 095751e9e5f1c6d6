#include "recommend_diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "recommend_format.hpp"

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

// "a; or b; or c"
std::string alternatives(const std::vector<std::string>& remedies) {
  std::string s;
  for (std::size_t r = 0; r < remedies.size(); ++r) s += (r ? "; or " : "") + remedies[r];
  return s;
}

std::string motion_name(const RecommendProblem& problem, int i) {
  return i >= 0 ? problem.motions[static_cast<std::size_t>(i)].name : std::string("-");
}

}  // namespace

void diagnose_safeguard(Recommender& rc, const RecommendProblem& problem, const RecommendOptions& options,
                        const Scene& scene, const std::vector<MotionBounds>& bs, const std::vector<double>& demand,
                        int closed_by_safeguard, Recommendation& out) {
  const std::size_t n = problem.motions.size();
  const double step = options.sensitivity ? options.sensitivity_step : 0.0;
  auto name_of = [&](int i) { return motion_name(problem, i); };
  // Friction cannot help: the safeguard criterion lifts the object at any mu_s. The answer is
  // the plate (sized in closed form), a restraint, or an isolator.
  out.termination = RecommendTermination::Infeasible;
  const std::size_t gov = governing_by_demand(demand, rc.allowed_failures());
  const SafeguardCriterion& sg = problem.safeguard;
  out.upper.mu_s = problem.mu_s_min;
  out.upper.motion = static_cast<int>(gov);
  out.upper.limit = "safeguard";
  std::ostringstream why;
  why << closed_by_safeguard << " of " << n << " motions exceed the safeguard limit: motion " << name_of(out.upper.motion)
      << " has demand ratio D = max |a_h| / (g + a_v) = "
      << (std::isfinite(demand[gov]) ? fmt(demand[gov]) : std::string("inf (g + a_v <= 0: the base falls away)"))
      << ", above b_eff / (FS h) = " << fmt(out.safeguard_limit_ratio) << " (b_eff = "
      << fmt(effective_half_width(problem.body, sg)) << " m, FS = " << fmt(sg.safety_factor)
      << ", h = " << fmt(problem.body.cg_height_m) << " m), so friction alone cannot keep the object from rocking";
  if (out.rigid_window.feasible) {
    why << " (the rigid model's best case, a perfectly flat rigid contact, would allow mu_s " << fmt(out.rigid_window.mu_lo)
        << " to " << fmt(out.rigid_window.mu_hi) << ")";
  }
  out.reason = why.str();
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
    std::ostringstream plate;
    plate << "a base plate of half-width at least " << fmt(b) << " m (total width " << fmt(2 * b) << " m"
          << (problem.base_plate && b > problem.base_plate->max_half_width_m
                  ? ", wider than base_plate.max_half_width " + fmt(problem.base_plate->max_half_width_m) + " m"
                  : std::string())
          << ") under the object: on it the object lifts only at a demand ratio of " << fmt(sp.demand_margin, 3)
          << " times motion " << name_of(sp.motion) << "'s (safety factor " << fmt(sg.safety_factor)
          << (step > 0 ? " with the +" + fmt(100 * step, 2) + " % intensity and size rows" : std::string()) << ")";
    if (pw.feasible) {
      plate << ", and a pad with mu_s = " << fmt(sp.recommended_mu_s, 2) << " (acceptable " << fmt(pw.lo, 2) << " to "
            << fmt(pw.hi, 2) << ") under the plate";
    } else {
      plate << "; on it no friction in the search range keeps the slide within the clearance, so more clearance "
               "is needed as well";
    }
    out.remedies.push_back(plate.str());
  }
  out.remedies.push_back("a restraint or mount that holds the object to its support");
  out.remedies.push_back("a base isolator that keeps the demand ratio the object feels below " +
                         fmt(out.safeguard_limit_ratio));
  out.message = "No pad friction alone works: " + out.reason + ". What would: " + alternatives(out.remedies) + ".";
}

void diagnose_empty_window(Recommender& rc, const RecommendProblem& problem, const RecommendOptions& options,
                           const Scene& scene, const std::vector<MotionBounds>& bs, const Window& w,
                           Recommendation& out) {
  const std::size_t n = problem.motions.size();
  auto name_of = [&](int i) { return motion_name(problem, i); };
  out.termination = RecommendTermination::Infeasible;
  std::ostringstream why;
  if (std::isnan(w.upper_only_hi)) {
    const int i = w.upper_only_motion;
    why << "no friction in [" << fmt(problem.mu_s_min) << ", " << fmt(problem.mu_s_max) << "] keeps it from "
        << (bs[static_cast<std::size_t>(i)].rock_limit == Limit::Acceleration ? "exceeding the acceleration limit"
                                                                          : "rocking")
        << ": motion " << name_of(i) << " breaks the limit \"" << to_string(bs[static_cast<std::size_t>(i)].rock_limit)
        << "\" even at mu_s = " << fmt(problem.mu_s_min);
    out.upper.mu_s = problem.mu_s_min;
    out.upper.motion = i;
    out.upper.limit = to_string(bs[static_cast<std::size_t>(i)].rock_limit);
    out.remedies.push_back("a wider base (base plate) or a restraint / base isolator: friction alone cannot prevent it");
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
    const double slide = right_worse ? ex[gov].first : ex[gov].second;
    const double room = right_worse ? cr : cl;
    out.clearance_needed_m = std::max(need_r, need_l);
    out.clearance_needed_left_m = need_l;
    out.clearance_needed_right_m = need_r;
    why << "the window is empty: above mu_s = " << fmt(best) << " "
        << (w.upper_only_motion >= 0 ? "motion " + name_of(w.upper_only_motion) + " breaks \"" +
                                           to_string(bs[static_cast<std::size_t>(w.upper_only_motion)].rock_limit) + "\""
                                     : std::string("the search range ends"))
        << ", and at that friction motion " << problem.motions[gov].name << " slides " << fmt(slide) << " m"
        << (symmetric ? std::string() : right_worse ? std::string(" to the right") : std::string(" to the left"))
        << ", more than the clearance " << fmt(room) << " m";
    out.remedies.push_back(symmetric ? "a clearance of at least " + fmt(out.clearance_needed_m.value()) + " m at mu_s = " + fmt(best)
                                     : "clearances of at least " + fmt(need_l) + " m to the left and " + fmt(need_r) +
                                           " m to the right at mu_s = " + fmt(best));
    out.upper.mu_s = best;
    out.upper.motion = w.upper_only_motion;
    out.upper.limit = w.upper_only_motion >= 0 ? to_string(bs[static_cast<std::size_t>(w.upper_only_motion)].rock_limit)
                                               : std::string("search_bound");
    out.lower.mu_s = best;
    out.lower.motion = static_cast<int>(gov);
    out.lower.limit = "clearance";
  }
  out.reason = why.str();
  // The base plate that would open it: with the spec's base_plate the design search above found
  // none in its range; otherwise search up to 5x the current half-width.
  const double b0 = std::max(problem.body.half_width_left_m, problem.body.half_width_right_m);
  const double phi = problem.base_plate ? problem.base_plate->max_half_width_m : 5 * b0;
  const std::optional<double> plate =
      problem.base_plate ? std::nullopt : rc.plate_needed(scene, b0, phi);
  if (plate) {
    out.base_plate_half_width_m = plate;
    out.remedies.push_back("a base plate of half-width " + fmt(*plate) + " m (total width " + fmt(2 * *plate) +
                           " m) under the object");
  } else {
    out.remedies.push_back("no base plate up to half-width " + fmt(phi) +
                           " m opens the window: restrain the object or put it on a base isolator");
  }
  out.message = "No pad friction works: " + out.reason + ". What would: " + alternatives(out.remedies) + ".";
}

}  // namespace plinth::detail

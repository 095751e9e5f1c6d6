#include "recommend_orient.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>

#include "plinth/objects/motion_pair.hpp"
#include "plinth/solver/simulate.hpp"
#include "recommend_bounds.hpp"  // kMaxKineticRatio, kInf, place_in
#include "recommend_search.hpp"
#include "recommend_sensitivity.hpp"

namespace plinth::detail {
namespace {

// One planar run: motion `motion` turned so that axis `axis` (0 width, 1 depth) lies at psi. Its
// planar motion is projected when it is simulated (planar()), not stored: most cases are
// screened out, and a copy per case was most of a pair run's memory traffic.
struct Case {
  std::size_t motion = 0;
  double psi_deg = 0.0;
  int axis = 0;
  double demand = 0.0;  // peak demand ratio along the axis
  double energy = 0.0;  // directional energy, integral of a^2 dt
};

FootprintAxis axis_of(int axis) { return axis == 0 ? FootprintAxis::Width : FootprintAxis::Depth; }

GroundMotion planar(const RecommendProblem& p, const Case& c) {
  return axis_motion(p.motions[c.motion], c.psi_deg, axis_of(c.axis));
}

bool symmetric(const RigidBody& b) { return b.half_width_left_m == b.half_width_right_m; }

// The demand ratio below which `body` cannot lift and is not closed by the safeguard, for the
// object as it is and in every sensitivity row (size and aspect ratio change the body by
// 1 +- step, intensity scales D by 1 + step). Below it the body slides as a point mass: a body
// that does not lift slides the same whatever its geometry (as plate_bounds in
// recommend_bounds.cpp uses), and rocking, the safeguard and eq. 3.2 (which needs D > b/h) do not
// apply.
double pure_sliding_ratio(const RigidBody& body, const RecommendProblem& p, const RecommendOptions& o) {
  auto limit = [&](const RigidBody& b) {
    double r = std::min(b.half_width_left_m, b.half_width_right_m) / b.cg_height_m;
    if (p.criterion == UpliftCriterion::Safeguard) r = std::min(r, safeguard_limit_ratio(b, p.safeguard));
    return r;
  };
  double r = limit(body);
  if (!o.sensitivity) return r;
  for (double k : {1 - o.sensitivity_step, 1 + o.sensitivity_step}) {
    RigidBody aspect = body;
    aspect.half_width_left_m *= k;
    aspect.half_width_right_m *= k;
    RigidBody size = aspect;
    size.cg_height_m *= k;
    r = std::min({r, limit(aspect), limit(size)});
  }
  return r / (1 + o.sensitivity_step);
}

// Keeps, of one motion's cases along one axis, those that go to the friction search.
// A case whose demand ratio D stays below mu_s_min (1 - scatter), the narrower b/h and (safeguard)
// b_eff / (FS h) cannot leave rest at any friction in the search range: it slides only when
// |a_h| > mu_s (g + a_v) and lifts only when D > b/h, so it passes every limit and needs no
// simulation (not with an acceleration limit: that is checked on the simulated peak).
// The sensitivity rows scale the motions by 1 + step and b/h by 1 - step: the threshold is lowered
// by (1 + step)^2 so that a case screened out stays at rest in every row too.
std::vector<std::size_t> screen(const std::vector<Case>& cases, const std::vector<std::size_t>& group,
                                const RecommendProblem& p, const RecommendOptions& o, const RigidBody& body, int* at_rest,
                                int* by_rank, std::vector<std::size_t>* others) {
  const double b_min = std::min(body.half_width_left_m, body.half_width_right_m);
  double rest = std::min(p.mu_s_min * (1 - p.pad.mu_s_scatter), b_min / body.cg_height_m);
  if (p.criterion == UpliftCriterion::Safeguard) rest = std::min(rest, safeguard_limit_ratio(body, p.safeguard));
  if (o.sensitivity) rest /= (1 + o.sensitivity_step) * (1 + o.sensitivity_step);
  if (p.limits.max_abs_acceleration_mps2) rest = -kInf;
  std::vector<std::size_t> by_demand = group;
  std::stable_sort(by_demand.begin(), by_demand.end(),
                   [&](std::size_t a, std::size_t b) { return cases[a].demand > cases[b].demand; });
  std::vector<std::size_t> keep{by_demand.front()};  // the largest D always (the safeguard closure is exact then)
  std::vector<std::size_t> movable;
  for (std::size_t c : by_demand) {
    if (cases[c].demand >= rest) movable.push_back(c);
  }
  const int limit = p.orientations.simulated_per_axis;
  if (limit == 0) {
    for (std::size_t c : movable) {
      if (c != keep.front()) keep.push_back(c);
    }
  } else {
    auto most_energy = std::max_element(movable.begin(), movable.end(),
                                        [&](std::size_t a, std::size_t b) { return cases[a].energy < cases[b].energy; });
    if (most_energy != movable.end() && *most_energy != keep.front() && static_cast<int>(keep.size()) < limit) {
      keep.push_back(*most_energy);
    }
    for (std::size_t c : movable) {
      if (static_cast<int>(keep.size()) >= limit) break;
      if (std::find(keep.begin(), keep.end(), c) == keep.end()) keep.push_back(c);
    }
  }
  int moving = static_cast<int>(movable.size());
  if (std::find(movable.begin(), movable.end(), keep.front()) == movable.end()) ++moving;  // kept although at rest
  *at_rest += static_cast<int>(group.size()) - moving;
  *by_rank += moving - static_cast<int>(keep.size());
  for (std::size_t c : movable) {
    if (std::find(keep.begin(), keep.end(), c) == keep.end()) others->push_back(c);
  }
  return keep;
}

// The worse of two planar outcomes of one motion: the lower rocking bound, then the higher
// sliding bound, then failing at the reference, then the larger demand.
bool worse(const MotionOutcome& a, const MotionOutcome& b) {
  if (a.rock_bound != b.rock_bound) return a.rock_bound < b.rock_bound;
  if (a.slide_bound != b.slide_bound) return a.slide_bound > b.slide_bound;
  if (a.at_reference.passes != b.at_reference.passes) return !a.at_reference.passes;
  return a.demand_ratio > b.demand_ratio;
}

// A planar sub-problem and the cases it holds (its motion k is cases[index[k]]).
struct Sub {
  RecommendProblem problem;
  std::vector<std::size_t> index;
  std::vector<std::size_t> others;  // cases that can leave rest but were ranked out (probed)
  Recommendation result;
};

// How far case c breaks a limit at the window's edge, by direct simulation at the worst corner of
// the pad box (as recommend_bounds.cpp): the slide beyond the clearance at the window's lower end
// (low corner), and the upper limits at its top (high corner; 1 when broken). <= 0: it passes.
// A check the case's demand ratio D decides is not simulated (exact): it neither slips nor lifts
// while D <= mu_s at the low corner (|a_h| <= mu_s (g + a_v) throughout) and D < b/h, and it
// cannot lift while D < b/h.
// *simulations counts the simulations run.
double probe_excess(const RecommendProblem& p, const RecommendOptions& o, const RigidBody& body, const Case& c,
                    double lo, double hi, int* simulations) {
  auto failed = [](const SimulationResult& r) {
    return r.termination == Termination::NumericalFailure || r.termination == Termination::EventCapReached;
  };
  SimulationOptions so = o.simulation;
  so.histories.clear();
  so.record_events = false;
  so.stop_on_overturn = true;
  so.stop_at_first_uplift = false;
  double excess = -kInf;
  const double b_min = std::min(body.half_width_left_m, body.half_width_right_m);
  const bool can_lift = c.demand >= b_min / body.cg_height_m;
  const bool slide_check = lo > p.mu_s_min && (can_lift || c.demand > lo * (1 - p.pad.mu_s_scatter));
  const bool upper_check = can_lift || p.limits.max_abs_acceleration_mps2.has_value();
  if (!slide_check && !upper_check) return excess;
  const GroundMotion motion = planar(p, c);
  if (slide_check) {
    const double mu_s = lo * (1 - p.pad.mu_s_scatter);
    ++*simulations;
    const SimulationResult r = simulate(body, Surface{mu_s, std::min(kMaxKineticRatio, p.pad.mu_k_ratio_min) * mu_s,
                                                      p.pad.restitution_max}, motion, so);
    if (failed(r)) return kInf;
    excess = std::max(r.max_slide_right - p.clearance_right_m, r.max_slide_left - p.clearance_left_m);
  }
  if (upper_check) {  // else it cannot lift
    so.stop_at_first_uplift = !p.limits.max_theta_over_alpha.has_value();
    const double mu_s = hi * (1 + p.pad.mu_s_scatter);
    ++*simulations;
    const SimulationResult r = simulate(body, Surface{mu_s, std::min(kMaxKineticRatio, p.pad.mu_k_ratio_max) * mu_s,
                                                      p.pad.restitution_max}, motion, so);
    if (failed(r)) return kInf;
    bool broken = p.limits.max_theta_over_alpha
                      ? (r.overturned || r.max_theta_over_alpha > *p.limits.max_theta_over_alpha)
                      : (!std::isnan(r.first_uplift_time_s) || r.overturned);
    if (p.limits.max_abs_acceleration_mps2 && r.peak_abs_acceleration_mps2 > *p.limits.max_abs_acceleration_mps2) broken = true;
    if (broken) excess = std::max(excess, 1.0);
  }
  return excess;
}

// Intersects two windows given as (feasible, lo, hi).
struct Range {
  bool feasible = false;
  double lo = NAN, hi = NAN;
};
Range intersect(Range a, Range b, double tol) {
  Range r;
  if (!a.feasible || !b.feasible) return r;
  r.lo = std::max(a.lo, b.lo);
  r.hi = std::min(a.hi, b.hi);
  r.feasible = r.hi - r.lo >= tol;
  return r;
}

// The two axes' answers combined: the window is the intersection (every axis must pass), the rest
// comes from the axis that closes it (its upper bound, or the infeasible one).
// Motion indices come out as the problem's (motion_of(sub, index in the sub)).
Recommendation combine(const RecommendProblem& p, const RecommendOptions& o, const Recommendation& w,
                       const Recommendation& d, const std::function<int(int, int)>& motion_of) {
  int gov_lower = 0;
  const Range rw{w.feasible(), w.mu_lo, w.mu_hi}, rd{d.feasible(), d.mu_lo, d.mu_hi};
  const Range both = intersect(rw, rd, o.mu_tol);
  const int gov = !w.feasible() ? 0 : !d.feasible() ? 1 : (w.mu_hi <= d.mu_hi ? 0 : 1);
  Recommendation out = gov == 0 ? w : d;
  gov_lower = gov;
  const std::array axis_windows{std::pair{w.mu_lo, w.mu_hi}, std::pair{d.mu_lo, d.mu_hi}};
  if (both.feasible) {
    gov_lower = w.mu_lo >= d.mu_lo ? 0 : 1;
    out.mu_lo = both.lo;
    out.mu_hi = both.hi;
    out.lower = gov_lower == 0 ? w.lower : d.lower;
    out.upper = gov == 0 ? w.upper : d.upper;
    std::tie(out.recommended_mu_s, out.placement) = place_in(both.lo, both.hi, out.upper.motion >= 0, o.uncapped_lower_margin);
    if (w.sensitivity.size() == d.sensitivity.size()) {
      for (std::size_t k = 0; k < out.sensitivity.size(); ++k) {
        SensitivityRow& row = out.sensitivity[k];
        const SensitivityRow& a = w.sensitivity[k];
        const SensitivityRow& b = d.sensitivity[k];
        const Range r = intersect({a.feasible, a.mu_lo, a.mu_hi}, {b.feasible, b.mu_lo, b.mu_hi}, o.mu_tol);
        row.feasible = r.feasible;
        row.mu_lo = r.lo;
        row.mu_hi = r.hi;
        row.upper_limit = (a.mu_hi <= b.mu_hi ? a : b).upper_limit;
      }
    }
    // The same robust placement in the rows' common window as one planar problem gets (margins,
    // each row's contains_recommendation, robust, failing_rows).
    out.robust = true;
    out.failing_rows.clear();
    Window combined;
    combined.feasible = true;
    combined.lo = both.lo;
    combined.hi = both.hi;
    combined.hi_motion = out.upper.motion;
    place_robustly(p, o, combined, out);
    out.pads.clear();
    for (const auto& pad : p.catalogue) {
      if (pad.purchasable && pad.mu_s_min >= both.lo && pad.mu_s_max <= both.hi) out.pads.push_back(pad);
    }
    // What to buy and how to check it, against the combined window (as recommend.cpp does).
    out.pads_ranked = rank_pads(p.catalogue, both.lo, both.hi, out.recommended_mu_s);
    out.acceptance_test = acceptance_test(both.lo, both.hi, p.pad.mu_s_scatter);
    // The sentence quotes both axes' windows (and, as before, no numerical-failure count).
    out.diagnosis.closure = Closure::Window;
    out.diagnosis.lower = (gov_lower == 0 ? w : d).diagnosis.lower;
    out.diagnosis.axis_windows = axis_windows;
    out.diagnosis.numerical_failures = 0;
  } else {
    out.termination = RecommendTermination::Infeasible;
    out.recommended_mu_s = out.mu_lo = out.mu_hi = NAN;
    out.margin_upper = out.margin_lower = NAN;
    out.pads.clear();
    if (w.feasible() && d.feasible()) {
      out.pads_ranked = rank_pads(p.catalogue, NAN, NAN, out.reference_mu_s);
      out.acceptance_test.reset();
      out.diagnosis.closure = Closure::AxesApart;
      out.diagnosis.axis_windows = axis_windows;
      out.diagnosis.remedies = {Remedy(RemedyKind::WiderAxis)};
      out.diagnosis.numerical_failures = 0;
    }
  }
  const Range rigid = intersect({w.rigid_window.feasible, w.rigid_window.mu_lo, w.rigid_window.mu_hi},
                                {d.rigid_window.feasible, d.rigid_window.mu_lo, d.rigid_window.mu_hi}, o.mu_tol);
  out.upper.motion = motion_of(gov, out.upper.motion);
  out.lower.motion = motion_of(gov_lower, out.lower.motion);
  if (out.safeguard_plate) {
    out.safeguard_plate->motion = motion_of(gov, out.safeguard_plate->motion);
    out.safeguard_plate->window.upper_motion = motion_of(gov, out.safeguard_plate->window.upper_motion);
    out.safeguard_plate->window.lower_motion = motion_of(gov, out.safeguard_plate->window.lower_motion);
  }
  const int rigid_hi = w.rigid_window.mu_hi <= d.rigid_window.mu_hi ? 0 : 1;
  const int rigid_lo = w.rigid_window.mu_lo >= d.rigid_window.mu_lo ? 0 : 1;
  out.rigid_window.feasible = rigid.feasible;
  out.rigid_window.mu_lo = rigid.lo;
  out.rigid_window.mu_hi = rigid.hi;
  out.rigid_window.upper_motion = motion_of(rigid_hi, (rigid_hi == 0 ? w : d).rigid_window.upper_motion);
  out.rigid_window.lower_motion = motion_of(rigid_lo, (rigid_lo == 0 ? w : d).rigid_window.lower_motion);
  out.rigid_window.upper_limit = (rigid_hi == 0 ? w : d).rigid_window.upper_limit;
  out.rigid_window.lower_limit = (rigid_lo == 0 ? w : d).rigid_window.lower_limit;
  out.safeguard_limit_ratio = std::min(w.safeguard_limit_ratio, d.safeguard_limit_ratio);
  out.simulations = w.simulations + d.simulations;
  out.numerical_failures = w.numerical_failures + d.numerical_failures;
  out.wall_time_s = w.wall_time_s + d.wall_time_s;
  return out;
}

}  // namespace

bool needs_orientations(const RecommendProblem& p) {
  if (p.depth_body || p.orientations.fixed_deg) return true;
  return std::any_of(p.motions.begin(), p.motions.end(), [](const GroundMotion& m) { return m.is_pair(); });
}

Recommendation recommend_oriented(const RecommendProblem& p, const RecommendOptions& o) {
  auto bad = [](const std::string& field, const std::string& what) { throw std::invalid_argument(field + ": " + what); };
  const OrientationSweep& os = p.orientations;
  if (os.simulated_per_axis < 0) bad("orientations.simulated_per_axis", "must be >= 0 (0 = all)");
  const bool two_profiles = p.depth_body && !(*p.depth_body == p.body);
  if (two_profiles) validate(*p.depth_body);
  // The requirement counts motions (pairs), each failing where any of its orientation cases
  // fails: the planar problem's cases are grouped by motion. Two profiles are two planar
  // problems whose windows intersect when every pair must pass; when a pair may fail, or a base
  // plate (square, widening both profiles alike) is sized, they are one problem whose cases run
  // on their axis's profile ("joint"), so that one pair's cases on both axes fail together.
  const int pair_failures = allowed_failures(static_cast<int>(p.motions.size()), p.required_fraction);
  const bool joint = two_profiles && (pair_failures > 0 || p.base_plate);

  OrientationSummary summary;
  summary.swept = !os.fixed_deg;
  summary.two_profiles = two_profiles;
  summary.psi_deg = orientation_angles(os);
  // With one symmetric profile and equal clearances, the depth axis at psi is the width axis at
  // psi + 90 mirrored (a -> -a), which the sweep over [0, 180) already holds: it is not run twice.
  const bool mirror = !two_profiles && symmetric(p.body) && p.clearance_left_m == p.clearance_right_m;
  const bool depth_runs = !(mirror && summary.swept);

  // With two profiles, the depth axis at psi feels the motion of the width axis at psi + 90
  // (the same projection), or at psi - 90 mirrored (a -> -a: the same slides with the sides
  // swapped, so equal clearances are needed). Where the demand ratio D of that motion is below
  // pure_sliding_ratio of both profiles, neither lifts in any row and both slide as the same point
  // mass: the depth case has the width case's bounds at every friction, and the width axis, whose
  // every case is searched, probed or proved at rest, answers for it (exact, no simulation). The
  // grid must hold psi + 90 (a step dividing 90); not with an acceleration limit.
  const double quarter = os.step_deg > 0 ? 90.0 / os.step_deg : 0.0;
  const bool can_carry = two_profiles && summary.swept && !p.limits.max_abs_acceleration_mps2 &&
                         quarter == std::round(quarter) &&
                         summary.psi_deg.size() == 2 * static_cast<std::size_t>(quarter);
  const double carry_below =
      can_carry ? std::min(pure_sliding_ratio(p.body, p, o), pure_sliding_ratio(*p.depth_body, p, o)) : -kInf;
  std::vector<bool> carried;
  std::vector<Case> cases;
  for (std::size_t i = 0; i < p.motions.size(); ++i) {
    for (std::size_t j = 0; j < summary.psi_deg.size(); ++j) {
      const double psi = summary.psi_deg[j];
      for (int axis = 0; axis < (depth_runs ? 2 : 1); ++axis) {
        Case c;
        c.motion = i;
        c.psi_deg = psi;
        c.axis = axis;
        const double dir = (psi + 90.0 * axis) * std::numbers::pi / 180.0;
        c.demand = directional_demand_ratio(p.motions[i], dir, o.simulation.gravity_mps2);
        const bool mirrored = j + static_cast<std::size_t>(quarter) >= summary.psi_deg.size();
        carried.push_back(axis == 1 && c.demand < carry_below &&
                          (!mirrored || p.clearance_left_m == p.clearance_right_m));
        if (carried.back()) ++summary.same_as_width;
        if (!carried.back()) c.energy = directional_energy(p.motions[i], dir);  // ranks only the searched
        cases.push_back(std::move(c));
      }
    }
  }
  summary.cases = static_cast<int>(cases.size());

  const bool two_subs = two_profiles && !joint;
  std::vector<Sub> subs(two_subs ? 2 : 1);
  for (std::size_t s = 0; s < subs.size(); ++s) {
    RecommendProblem& sp = subs[s].problem;
    sp = p;
    sp.body = s == 0 ? p.body : *p.depth_body;
    if (!joint) sp.depth_body.reset();
    sp.orientations = OrientationSweep{};
    // Every case must pass within its sub-problem; failures allowed are counted over the pairs.
    if (pair_failures == 0) sp.required_fraction = 1.0;
    sp.motions.clear();
    sp.harmonic.clear();
  }
  auto body_of_axis = [&](int axis) -> const RigidBody& { return two_profiles && axis == 1 ? *p.depth_body : p.body; };
  for (std::size_t i = 0; i < p.motions.size(); ++i) {
    for (int axis = 0; axis < (depth_runs ? 2 : 1); ++axis) {
      std::vector<std::size_t> group;
      for (std::size_t c = 0; c < cases.size(); ++c) {
        if (cases[c].motion == i && cases[c].axis == axis && !carried[c]) group.push_back(c);
      }
      if (group.empty()) continue;
      Sub& sub = subs[two_subs ? static_cast<std::size_t>(axis) : 0];
      for (std::size_t c : screen(cases, group, p, o, body_of_axis(axis), &summary.screened_at_rest,
                                  &summary.screened_by_rank, &sub.others)) {
        sub.index.push_back(c);
        sub.problem.motions.push_back(planar(p, cases[c]));
        // A projected harmonic is a harmonic of the projected amplitude: eq. 3.2 still applies.
        sub.problem.harmonic.push_back(i < p.harmonic.size() && p.harmonic[i]);
      }
    }
  }
  // The ranked-out orientations are checked at the edges of the window found without them: one
  // simulation per edge each, not a bound search. Those that fail join the search (for each motion
  // and axis the one that fails by most) and the window is found again, until every orientation
  // passes at both edges (so each one's own bounds lie outside the window, as the search assumes:
  // sliding decreases and uplift increases with friction) or kMaxRounds.
  constexpr int kMaxRounds = 4;
  long probe_simulations = 0;
  bool verified = true;
  for (auto& sub : subs) {
    if (sub.problem.motions.empty()) continue;  // every depth case carried by the width axis
    if (p.harmonic.empty()) sub.problem.harmonic.clear();
    for (int round = 0;; ++round) {
      if (pair_failures > 0 || joint) {  // one planar problem: its cases grouped by pair
        MotionGroups groups{{}, static_cast<int>(p.motions.size())};
        for (std::size_t c : sub.index) {
          groups.motion_of_case.push_back(static_cast<int>(cases[c].motion));
          if (joint) groups.on_depth.push_back(cases[c].axis == 1);
        }
        sub.result = recommend_planar(sub.problem, o, &groups);
      } else {
        sub.result = recommend(sub.problem, o);
      }
      if (!sub.result.feasible() || sub.others.empty()) break;
      // With failures allowed, a pair that cannot close the window (it fails throughout it, or
      // wherever the other pairs already use up the failures allowed: may_close) is one of the
      // failures it allows: another case of it keeps every count in the window within the
      // requirement, and adding failures cannot widen another run, so its ranked-out cases need
      // no check this round.
      std::vector<bool> skip(p.motions.size(), false);
      if (pair_failures > 0) {
        std::vector<MotionBounds> searched;
        MotionGroups groups{{}, static_cast<int>(p.motions.size())};
        for (std::size_t k = 0; k < sub.index.size(); ++k) {
          MotionBounds b;
          b.rock_ok = sub.result.per_motion[k].rock_bound;
          b.slide_ok = sub.result.per_motion[k].slide_bound;
          searched.push_back(b);
          groups.motion_of_case.push_back(static_cast<int>(cases[sub.index[k]].motion));
        }
        const std::vector<bool> may = may_close(fold_by_motion(searched, groups), sub.result.mu_lo, sub.result.mu_hi,
                                                pair_failures);
        for (std::size_t i = 0; i < may.size(); ++i) skip[i] = !may[i];
      }
      std::vector<double> excess(sub.others.size(), -kInf);
      std::vector<int> runs(sub.others.size(), 0);
      detail::parallel_for(sub.others.size(), o.threads, [&](std::size_t k) {
        if (skip[cases[sub.others[k]].motion]) return;
        const Case& ck = cases[sub.others[k]];
        excess[k] = probe_excess(p, o, body_of_axis(ck.axis), ck, sub.result.mu_lo, sub.result.mu_hi, &runs[k]);
      });
      for (int n : runs) probe_simulations += n;
      for (std::size_t c : sub.others) summary.probed += skip[cases[c].motion] ? 0 : 1;
      // The worst failing case of each motion and axis joins the search.
      std::vector<std::size_t> add;
      for (std::size_t k = 0; k < sub.others.size(); ++k) {
        if (!(excess[k] > 0)) continue;
        const Case& ck = cases[sub.others[k]];
        bool worst = true;
        for (std::size_t j = 0; j < sub.others.size(); ++j) {
          const Case& cj = cases[sub.others[j]];
          if (j != k && cj.motion == ck.motion && cj.axis == ck.axis && excess[j] > 0 &&
              (excess[j] > excess[k] || (excess[j] == excess[k] && j < k))) {
            worst = false;
          }
        }
        if (worst) add.push_back(sub.others[k]);
      }
      if (add.empty()) break;
      if (round + 1 >= kMaxRounds) {
        verified = false;
        break;
      }
      for (std::size_t c : add) {
        sub.index.push_back(c);
        sub.problem.motions.push_back(planar(p, cases[c]));
        if (!p.harmonic.empty()) sub.problem.harmonic.push_back(p.harmonic[cases[c].motion]);
        sub.others.erase(std::find(sub.others.begin(), sub.others.end(), c));
      }
      summary.added_by_probe += static_cast<int>(add.size());
      summary.screened_by_rank -= static_cast<int>(add.size());
    }
    summary.simulated += static_cast<int>(sub.index.size());
  }

  // Case index of sub s's motion k -> the problem's motion.
  const std::function<int(int, int)> motion_of = [&](int s, int k) {
    return k < 0 ? -1 : static_cast<int>(cases[subs[static_cast<std::size_t>(s)].index[static_cast<std::size_t>(k)]].motion);
  };
  // Each axis's diagnosis names its sub-problem's motions: as the cases of the problem's motions.
  for (auto& sub : subs) {
    const auto case_of = [&](MotionRef& m) {
      if (m.motion < 0) return;
      const Case& c = cases[sub.index[static_cast<std::size_t>(m.motion)]];
      m = MotionRef{static_cast<int>(c.motion), c.psi_deg, axis_of(c.axis)};
    };
    RecommendDiagnosis& dg = sub.result.diagnosis;
    case_of(dg.upper);
    case_of(dg.lower);
    for (Remedy& rem : dg.remedies) case_of(rem.motion);
  }
  Recommendation out;
  if (subs.size() == 2 && !subs[1].problem.motions.empty()) {
    out = combine(p, o, subs[0].result, subs[1].result, motion_of);
    // per_motion[].at_reference at the combined reference friction (the combined recommendation,
    // or the governing axis's reference when infeasible), not at each axis's own.
    if (out.feasible()) out.reference_mu_s = out.recommended_mu_s;
    for (auto& sub : subs) {
      if (sub.result.reference_mu_s == out.reference_mu_s || sub.problem.motions.empty()) continue;
      std::vector<bool> lifted;
      const std::vector<MotionCheck> checks = checks_at(sub.problem, o, out.reference_mu_s, &lifted, &probe_simulations);
      for (std::size_t k = 0; k < sub.result.per_motion.size(); ++k) {
        MotionOutcome& mo = sub.result.per_motion[k];
        mo.at_reference = checks[k];
        mo.rigid_uplift_at_reference = lifted[k];
        if (mo.enlarged_uplift) mo.criteria_agree = (*mo.enlarged_uplift == mo.rigid_uplift_at_reference);
      }
      sub.result.reference_mu_s = out.reference_mu_s;
    }
  } else {
    out = subs[0].result;
    if (two_subs) {  // the depth axis carried whole: its profile's safeguard limit still counts
      out.safeguard_limit_ratio = std::min(out.safeguard_limit_ratio, safeguard_limit_ratio(*p.depth_body, p.safeguard));
      out.diagnosis.depth_axis_carried = true;
    }
    out.upper.motion = motion_of(0, out.upper.motion);
    out.lower.motion = motion_of(0, out.lower.motion);
    out.rigid_window.upper_motion = motion_of(0, out.rigid_window.upper_motion);
    out.rigid_window.lower_motion = motion_of(0, out.rigid_window.lower_motion);
    if (out.safeguard_plate) {
      out.safeguard_plate->motion = motion_of(0, out.safeguard_plate->motion);
      out.safeguard_plate->window.upper_motion = motion_of(0, out.safeguard_plate->window.upper_motion);
      out.safeguard_plate->window.lower_motion = motion_of(0, out.safeguard_plate->window.lower_motion);
    }
  }
  out.simulations += probe_simulations;

  // Per motion: the worst orientation and axis.
  out.per_motion.assign(p.motions.size(), MotionOutcome{});
  std::vector<bool> seen(p.motions.size(), false);
  std::vector<std::pair<int, int>> from(p.motions.size(), {-1, -1});  // (sub, k) of the worst case
  for (std::size_t s = 0; s < subs.size(); ++s) {
    const Recommendation& r = subs[s].result;
    for (std::size_t k = 0; k < r.per_motion.size(); ++k) {
      const Case& c = cases[subs[s].index[k]];
      MotionOutcome mo = r.per_motion[k];
      if (seen[c.motion] && !worse(mo, out.per_motion[c.motion])) continue;
      mo.orientation_deg = c.psi_deg;
      mo.axis = to_string(axis_of(c.axis));
      mo.axis_demand_ratio = mo.demand_ratio;
      out.per_motion[c.motion] = std::move(mo);
      seen[c.motion] = true;
      from[c.motion] = {static_cast<int>(s), static_cast<int>(k)};
    }
  }
  for (std::size_t i = 0; i < p.motions.size(); ++i) {
    MotionOutcome& mo = out.per_motion[i];
    mo.name = p.motions[i].name;
    mo.pga_mps2 = rotd100_pga(p.motions[i]);
    mo.demand_ratio = rotd100_demand_ratio(p.motions[i], o.simulation.gravity_mps2);
  }
  if (out.curves) {
    FrictionCurve fc;
    fc.mu_s = out.curves->mu_s;
    for (std::size_t i = 0; i < p.motions.size(); ++i) {
      const auto [s, k] = from[i];
      const FrictionCurve& src = *subs[static_cast<std::size_t>(s)].result.curves;
      fc.max_theta_over_alpha.push_back(src.max_theta_over_alpha[static_cast<std::size_t>(k)]);
      fc.max_slide_m.push_back(src.max_slide_m[static_cast<std::size_t>(k)]);
    }
    out.curves = std::move(fc);
  }

  // Warnings of every axis, each once, on the problem's motions.
  std::vector<RecommendWarning> warnings;
  std::set<std::pair<std::string, std::string>> have;
  for (std::size_t s = 0; s < subs.size(); ++s) {
    for (RecommendWarning wn : subs[s].result.warnings) {
      wn.motion = motion_of(static_cast<int>(s), wn.motion);
      if (have.insert({wn.code, wn.message}).second) warnings.push_back(std::move(wn));
    }
  }
  warnings.push_back(RecommendWarning{
      "planar_axes",
      "each footprint axis is a planar model under the pair projected onto it, at every orientation; coupling "
      "between the axes, wobbling and twist (3D rocking) are not modelled (docs/physics.md \"Two horizontal "
      "components\")",
      -1, "motions"});
  if (!verified) {
    warnings.push_back(RecommendWarning{"orientation_screen_unverified",
                                        "some ranked-out orientations still break a limit at the window's edges after " +
                                            std::to_string(kMaxRounds) +
                                            " rounds; give \"orientations\": {\"simulated_per_axis\": 0} to search them all",
                                        -1, "orientations"});
  }
  out.warnings = std::move(warnings);
  out.required_motions = static_cast<int>(p.motions.size()) - pair_failures;  // pairs, each at its worst orientation
  out.orientations = std::move(summary);
  return out;
}

}  // namespace plinth::detail

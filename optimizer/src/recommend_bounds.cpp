// Each motion's own friction bounds: the lowest nominal mu_s at which it breaks an upper limit
// (at the high corner of the pad's uncertainty) and the highest below it at which it slides past
// the clearance (at the low corner), bracketed by a scan and polished (recommend_search.hpp).
#include <algorithm>
#include <cmath>

#include "recommend_bounds.hpp"

namespace plinth::detail {

Scene scene_of(const RecommendProblem& p, const MotionGroups* groups) {
  // The aliasing constructor with no owner: a view of p.motions.
  Scene sc{p.body, std::shared_ptr<const std::vector<GroundMotion>>(std::shared_ptr<void>(), &p.motions),
           p.clearance_left_m, p.clearance_right_m, p.pad.mu_k_ratio_min, p.pad.mu_k_ratio_max};
  if (groups && !groups->on_depth.empty() && p.depth_body) {
    sc.depth_body = p.depth_body;
    sc.on_depth = std::make_shared<const std::vector<bool>>(groups->on_depth);
  }
  return sc;
}

Scene on_base_plate(const Scene& object, double half_width_m) {
  Scene s = object;
  s.body = on_base_plate(object.body, half_width_m);
  if (object.depth_body) s.depth_body = on_base_plate(*object.depth_body, half_width_m);
  return s;
}

double narrowest_half_width(const Scene& sc) {
  double b = std::min(sc.body.half_width_left_m, sc.body.half_width_right_m);
  if (sc.depth_body) b = std::min({b, sc.depth_body->half_width_left_m, sc.depth_body->half_width_right_m});
  return b;
}

double safeguard_limit_ratio(const Scene& sc, const SafeguardCriterion& sg) {
  const double r = plinth::safeguard_limit_ratio(sc.body, sg);
  return sc.depth_body ? std::min(r, plinth::safeguard_limit_ratio(*sc.depth_body, sg)) : r;
}

SimulationOptions summary_options(const SimulationOptions& base, bool stop_at_first_uplift) {
  SimulationOptions so = base;
  so.histories.clear();
  so.record_events = false;
  so.stop_on_overturn = true;
  so.stop_at_first_uplift = stop_at_first_uplift;
  return so;
}

int Recommender::motion_count() const {
  return groups_ ? groups_->motions : static_cast<int>(p_.motions.size());
}

int Recommender::allowed_failures() const {
  return groups_ ? detail::allowed_failures(groups_->motions, p_.required_fraction) : detail::allowed_failures(p_);
}

std::vector<std::vector<std::size_t>> Recommender::cases_of_motions() const {
  std::vector<std::vector<std::size_t>> out(static_cast<std::size_t>(motion_count()));
  for (std::size_t c = 0; c < p_.motions.size(); ++c) {
    out[groups_ ? static_cast<std::size_t>(groups_->motion_of_case[c]) : c].push_back(c);
  }
  return out;
}

int Recommender::failing_motions(const std::vector<bool>& case_fails) const {
  int count = 0;
  for (const auto& cases : cases_of_motions()) {
    count += std::any_of(cases.begin(), cases.end(), [&](std::size_t c) { return case_fails[c]; }) ? 1 : 0;
  }
  return count;
}

// With groups, the window of the motions' folded bounds, its indices turned back into the cases
// that set each side.
Window Recommender::window(const std::vector<MotionBounds>& bs) const {
  if (!groups_) return detail::window(bs, window_rule(p_, o_));
  WindowRule rule = window_rule(p_, o_);
  rule.allowed_failures = allowed_failures();
  std::vector<int> rock_case, slide_case;
  Window w = detail::window(fold_by_motion(bs, *groups_, &rock_case, &slide_case), rule);
  auto to_case = [](const std::vector<int>& of, int i) { return i < 0 ? -1 : of[static_cast<std::size_t>(i)]; };
  w.hi_motion = to_case(rock_case, w.hi_motion);
  w.upper_only_motion = to_case(rock_case, w.upper_only_motion);
  w.lo_motion = to_case(slide_case, w.lo_motion);
  return w;
}

void Recommender::progress(const std::string& stage, double f) {
  if (!o_.progress) return;
  std::lock_guard lock(progress_mutex_);
  o_.progress(stage, f);
}

Surface Recommender::rock_surface(const Scene& sc, double mu) const {
  const double mu_s = mu * (1 + p_.pad.mu_s_scatter);
  return Surface{mu_s, std::min(kMaxKineticRatio, sc.ratio_max) * mu_s, p_.pad.restitution_max};
}
Surface Recommender::slide_surface(const Scene& sc, double mu) const {
  const double mu_s = mu * (1 - p_.pad.mu_s_scatter);
  return Surface{mu_s, std::min(kMaxKineticRatio, sc.ratio_min) * mu_s, p_.pad.restitution_max};
}
Surface Recommender::nominal_surface(const Scene& sc, double mu) const {
  const double e = p_.pad.restitution_min && p_.pad.restitution_max
                       ? 0.5 * (*p_.pad.restitution_min + *p_.pad.restitution_max)
                       : NAN;
  return Surface{mu, std::min(kMaxKineticRatio, 0.5 * (sc.ratio_min + sc.ratio_max)) * mu,
                 std::isnan(e) ? std::optional<double>{} : std::optional<double>{e}};
}

SimulationResult Recommender::run(const RigidBody& body, const Surface& s, const GroundMotion& m,
                                  const SimulationOptions& so) {
  ++sims_;
  return simulate(body, s, m, so);
}

// The upper limits (rocking / theta, acceleration) at the high corner; None when they hold.
// "No uplift at all" is answered at the first uplift; a theta limit needs the rocking.
Limit Recommender::upper_violation(const Scene& sc, std::size_t i, double mu) {
  const SimulationResult r = run(sc.body_of(i), rock_surface(sc, mu), sc.motions()[i],
                                 summary_options(o_.simulation, !p_.limits.max_theta_over_alpha.has_value()));
  return upper_violation(r);
}
// A run that ends in a numerical failure or the event cap counts as failing (conservative).
Limit Recommender::upper_violation(const SimulationResult& r) const {
  if (r.termination == Termination::NumericalFailure || r.termination == Termination::EventCapReached) {
    ++failures_;
    return Limit::NumericalFailure;
  }
  if (!p_.limits.max_theta_over_alpha) {
    if (!std::isnan(r.first_uplift_time_s) || r.overturned) return Limit::Uplift;
  } else if (r.overturned || r.max_theta_over_alpha > *p_.limits.max_theta_over_alpha) {
    return Limit::ThetaOverAlpha;
  }
  if (p_.limits.max_abs_acceleration_mps2 && r.peak_abs_acceleration_mps2 > *p_.limits.max_abs_acceleration_mps2) {
    return Limit::Acceleration;
  }
  return Limit::None;
}

// The clearance needs only the summary: the solver reports the excursions to either side
// exactly (at the stick events), so no history is recorded.
SimulationOptions Recommender::slide_options() const { return summary_options(o_.simulation, false); }

// Worst slide beyond the clearance: > 0 means the clearance is exceeded (m).
double Recommender::slide_excess(const Scene& sc, const SimulationResult& r) const {
  if (r.termination == Termination::NumericalFailure || r.termination == Termination::EventCapReached) {
    ++failures_;
    return kInf;
  }
  return std::max(r.max_slide_right - sc.clearance_right_m, r.max_slide_left - sc.clearance_left_m);
}
bool Recommender::slide_fails(const Scene& sc, std::size_t i, double mu) {
  return slide_excess(sc, run(sc.body_of(i), slide_surface(sc, mu), sc.motions()[i], slide_options())) > 0.0;
}
std::pair<double, double> Recommender::worst_slide(const Scene& sc, std::size_t i, double mu) {
  const SimulationResult r = run(sc.body_of(i), slide_surface(sc, mu), sc.motions()[i], slide_options());
  return {r.max_slide_right, r.max_slide_left};
}

std::vector<double> Recommender::grid() const {
  const int n = std::max(2, o_.scan_points);
  std::vector<double> g(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    g[static_cast<std::size_t>(k)] = p_.mu_s_min * std::pow(p_.mu_s_max / p_.mu_s_min, double(k) / (n - 1));
  }
  return g;
}

Bracket Recommender::polish(const std::function<bool(double)>& fails, double ok, double fail) {
  return polish_bracket(fails, {ok, fail, 0}, o_.mu_tol, o_.polish == BoundPolish::NloptDirect, o_.polish_max_evaluations);
}

// The narrower side's b/h is the one that lifts first.
bool Recommender::enlarged_uplift(const Scene& sc, std::size_t i) const {
  const RigidBody& body = sc.body_of(i);
  const double gamma = std::min(body.half_width_left_m, body.half_width_right_m) / body.cg_height_m;
  return enlarged_criterion_uplift(gamma, gamma, peak_demand_ratio(sc.motions()[i], o_.simulation.gravity_mps2));
}

// The rigid body cannot lift off under motion i at any friction, so the upper limits hold without
// a simulation: at rest a corner unloads only when h |a_h| > b_c (g + a_v), and while it slides
// the friction force mu_k N <= mu_s N < m |a_h| <= D N (it slides only when |a_h| > mu_s (g + a_v))
// is below the b_min / h N that would lift it (Shenton 1996 for the block; the moment balance
// holds for any rigid body). Hence D < b_min / h: no uplift, no rocking, no overturn. An
// acceleration limit still needs the simulation.
bool Recommender::cannot_lift(const Scene& sc, std::size_t i) const {
  if (p_.limits.max_abs_acceleration_mps2) return false;
  const RigidBody& body = sc.body_of(i);
  const double b_min = std::min(body.half_width_left_m, body.half_width_right_m);
  return peak_demand_ratio(sc.motions()[i], o_.simulation.gravity_mps2) < b_min / body.cg_height_m;
}

// The limit that closes motion i at every friction by geometry alone: Safeguard (D above
// b_eff / (FS h)), EnlargedSlideRock (rigid criterion with eq. 3.2, harmonic motions), or None.
// One pass over the samples; nothing is simulated.
Limit Recommender::geometric_closure(const Scene& sc, std::size_t i) const {
  if (p_.criterion == UpliftCriterion::Safeguard) {
    const double d = peak_demand_ratio(sc.motions()[i], o_.simulation.gravity_mps2);
    return sc.demand_factor * d > plinth::safeguard_limit_ratio(sc.body_of(i), p_.safeguard) ? Limit::Safeguard
                                                                                              : Limit::None;
  }
  if (p_.limits.enlarged_slide_rock && is_harmonic(i) && enlarged_uplift(sc, i)) return Limit::EnlargedSlideRock;
  return Limit::None;
}

// hint: the nominal bounds, to start near them (sensitivity runs); without a hint, the coarse
// scan over the whole range. need_rigid: also the rigid model's bounds of a motion that geometry
// closes (for the rigid window); otherwise such a motion costs no simulation.
MotionBounds Recommender::bounds(const Scene& sc, std::size_t i, const MotionBounds* hint, bool need_rigid) {
  MotionBounds b;
  const Limit closed = geometric_closure(sc, i);
  if (closed != Limit::None && !need_rigid) {
    b.rock_ok = -kInf;
    b.rock_limit = closed;
    b.slide_ok = kInf;
    b.rigid_rock_ok = NAN;
    return b;
  }
  // Apply the geometric closure on every return path below (the rigid bounds are kept).
  auto close = [&](MotionBounds r) {
    if (closed != Limit::None) {
      r.rock_ok = -kInf;
      r.rock_limit = closed;
    }
    return r;
  };
  Limit limit_seen = Limit::None;
  auto rock_fails = [&](double mu) {
    const Limit v = upper_violation(sc, i, mu);
    if (v != Limit::None) limit_seen = v;
    return v != Limit::None;
  };
  auto record_rock = [&](double ok, double fail) {
    const Bracket br = polish(rock_fails, ok, fail);
    b.rock_ok = br.ok;
    b.evaluations += br.evaluations;
    // The limit named is the one broken at the failing end of the final bracket.
    b.rock_limit = upper_violation(sc, i, br.fail);
  };
  const std::vector<double> g = grid();
  if (cannot_lift(sc, i)) {
    b.rock_ok = kInf;  // proved, not simulated: the rocking limit holds at every friction
  } else if (hint == nullptr || !std::isfinite(hint->rigid_rock_ok)) {
    b.rock_ok = kInf;
    for (std::size_t k = 0; k < g.size(); ++k) {
      ++b.evaluations;
      if (rock_fails(g[k])) {
        if (k == 0) {
          b.rock_ok = -kInf;
          b.rock_limit = limit_seen;
        } else {
          record_rock(g[k - 1], g[k]);
        }
        break;
      }
    }
  } else {
    // Step geometrically from the hint until the status flips.
    double mu = std::clamp(hint->rigid_rock_ok, p_.mu_s_min, p_.mu_s_max);
    const double step = 1.1;
    ++b.evaluations;
    if (rock_fails(mu)) {
      double fail = mu;
      for (;;) {
        if (fail <= p_.mu_s_min) {
          b.rock_ok = -kInf;
          b.rock_limit = limit_seen;
          break;
        }
        const double next = std::max(p_.mu_s_min, fail / step);
        ++b.evaluations;
        if (!rock_fails(next)) {
          record_rock(next, fail);
          break;
        }
        fail = next;
      }
    } else {
      double ok = mu;
      for (;;) {
        if (ok >= p_.mu_s_max) {
          b.rock_ok = kInf;
          break;
        }
        const double next = std::min(p_.mu_s_max, ok * step);
        ++b.evaluations;
        if (rock_fails(next)) {
          record_rock(ok, next);
          break;
        }
        ok = next;
      }
    }
  }
  b.rigid_rock_ok = b.rock_ok;
  b.rigid_rock_limit = b.rock_limit;
  if (b.rock_ok == -kInf) {
    b.slide_ok = kInf;  // nothing passes; the slide bound is moot
    return close(b);
  }

  // Sliding: the highest failing mu below the rock bound (clearance broken for mu below it).
  const double top = std::min(p_.mu_s_max, b.rock_ok);
  auto slide_fail = [&](double mu) { return slide_fails(sc, i, mu); };
  auto record_slide = [&](double ok, double fail) {
    const Bracket br = polish(slide_fail, ok, fail);
    b.slide_ok = br.ok;
    b.evaluations += br.evaluations;
  };
  ++b.evaluations;
  if (slide_fail(top)) {
    b.slide_ok = kInf;
    return close(b);
  }
  std::vector<double> down;
  if (hint == nullptr || !std::isfinite(hint->slide_ok)) {
    for (auto it = g.rbegin(); it != g.rend(); ++it) {
      if (*it < top) down.push_back(*it);
    }
  } else {
    for (double mu = std::min(top, hint->slide_ok * 1.1); mu > p_.mu_s_min; mu /= 1.1) down.push_back(mu);
    down.push_back(p_.mu_s_min);
  }
  double ok = top;
  b.slide_ok = -kInf;
  for (double mu : down) {
    if (mu >= ok) continue;
    ++b.evaluations;
    if (slide_fail(mu)) {
      record_slide(ok, mu);
      break;
    }
    ok = mu;
  }
  return close(b);
}

std::vector<MotionBounds> Recommender::all_bounds(const Scene& sc, const std::vector<MotionBounds>* hints,
                                                  const std::vector<bool>* only, const std::string& stage,
                                                  bool need_rigid) {
  std::vector<MotionBounds> out(sc.motions().size());
  std::atomic<std::size_t> done{0};
  parallel_for(sc.motions().size(), o_.threads, [&](std::size_t i) {
    // The geometric closure is re-evaluated for every motion of every scene (a varied intensity
    // or size moves D or b_eff across the limit); a nominally closed motion is re-solved.
    const bool hint_closed = hints && (*hints)[i].rock_ok == -kInf && closed_by_geometry((*hints)[i].rock_limit);
    if (only && !(*only)[i] && hints && !hint_closed) {
      out[i] = (*hints)[i];
      const Limit closed = geometric_closure(sc, i);
      if (closed != Limit::None) {
        out[i].rock_ok = -kInf;
        out[i].rock_limit = closed;
      }
    } else {
      out[i] = bounds(sc, i, hints ? &(*hints)[i] : nullptr, need_rigid);
    }
    progress(stage, double(++done) / double(sc.motions().size()));
  });
  return out;
}

// Reuses the object's clearance bound where that is exact: when the plate cannot lift
// (cannot_lift) and every slide run of the object's search had mu_s (1 - scatter) below
// b_min / h, neither body lifts in those runs, and a body that does not lift slides as a point
// mass, whatever its geometry; so the same runs would give the same bound. Other motions are
// solved, warm-started.
std::vector<MotionBounds> Recommender::plate_bounds(const Scene& object, const std::vector<MotionBounds>& own,
                                                    const Scene& plated) {
  std::vector<MotionBounds> out(own.size());
  std::vector<bool> solve(own.size(), false);
  for (std::size_t i = 0; i < own.size(); ++i) {
    const RigidBody& body = object.body_of(i);
    const double b_min = std::min(body.half_width_left_m, body.half_width_right_m);
    const double top = std::min(p_.mu_s_max, own[i].rigid_rock_ok);
    const bool pure_sliding = std::isfinite(top) && top * (1 - p_.pad.mu_s_scatter) < b_min / body.cg_height_m;
    if (own[i].slide_ok != kInf && pure_sliding && cannot_lift(plated, i) && geometric_closure(plated, i) == Limit::None) {
      out[i].rock_ok = out[i].rigid_rock_ok = kInf;
      out[i].slide_ok = own[i].slide_ok;
    } else {
      solve[i] = true;
    }
  }
  parallel_for(own.size(), o_.threads, [&](std::size_t i) {
    if (solve[i]) out[i] = bounds(plated, i, &own[i], false);
  });
  return out;
}

}  // namespace plinth::detail

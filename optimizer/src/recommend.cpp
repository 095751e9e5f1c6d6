#include "plinth/optimizer/recommend.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "recommend_orient.hpp"
#include "recommend_search.hpp"

namespace plinth {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// mu_k = mu_s exactly makes the solver's stick-slip decision stall ("more than 1000 mode
// changes at one instant"); 1e-4 below it changes no result at the tolerances used.
constexpr double kMaxKineticRatio = 0.9999;

// Bisection for the narrowest base-plate half-width that opens the window, from `closed`
// (does not open) to `open` (opens), to within tol.
template <class Opens>
double narrowest_opening(double closed, double open, double tol, Opens&& opens) {
  while (open - closed > tol) {
    const double mid = 0.5 * (closed + open);
    (opens(mid) ? open : closed) = mid;
  }
  return open;
}

std::string fmt(double x, int digits = 3) {
  std::ostringstream os;
  os.precision(digits);
  os << x;
  return os.str();
}

// The inputs that the sensitivity runs vary; everything a bound search needs.
struct Scene {
  RigidBody body;
  std::vector<GroundMotion> motions;
  double clearance_left_m = 0.0, clearance_right_m = 0.0;
  double ratio_min = 0.8, ratio_max = 0.95;
  // The safeguard criterion compares demand_factor x D with its limit: 1 for the object as it is,
  // 1 + sensitivity_step when a base plate is sized (the plate takes the rows' margin).
  double demand_factor = 1.0;
};

// One motion's own bounds. Failure sets: upper limit broken for mu > rock_ok (fails within
// mu_tol above it); clearance broken for mu < slide_ok. -inf / +inf: at / beyond the search
// range (rock_ok = -inf: fails at mu_s_min already; slide_ok = +inf: no passing mu below the
// rock bound).
struct MotionBounds {
  double rock_ok = kInf;
  std::string rock_limit;
  double slide_ok = -kInf;
  // The simulator's bound, before the safeguard criterion or eq. 3.2 close the motion; NaN when
  // it was not computed (a closed motion in a run that needs no rigid window).
  double rigid_rock_ok = kInf;
  std::string rigid_rock_limit;
  int evaluations = 0;
};

struct Window {
  bool feasible = false;
  double lo = NAN, hi = NAN;
  int lo_motion = -1, hi_motion = -1;
  std::string lo_limit, hi_limit;
  double upper_only_hi = NAN;  // top of the mu range where the upper limits alone hold
  int upper_only_motion = -1;  // the motion that sets it
};

class Recommender {
 public:
  Recommender(const RecommendProblem& p, const RecommendOptions& o) : p_(p), o_(o) {}

  long simulations() const { return sims_.load(); }
  long numerical_failures() const { return failures_.load(); }

  void progress(const std::string& stage, double f) {
    if (!o_.progress) return;
    std::lock_guard lock(progress_mutex_);
    o_.progress(stage, f);
  }

  Surface rock_surface(const Scene& sc, double mu) const {
    const double mu_s = mu * (1 + p_.pad.mu_s_scatter);
    return Surface{mu_s, std::min(kMaxKineticRatio, sc.ratio_max) * mu_s, p_.pad.restitution_max};
  }
  Surface slide_surface(const Scene& sc, double mu) const {
    const double mu_s = mu * (1 - p_.pad.mu_s_scatter);
    return Surface{mu_s, std::min(kMaxKineticRatio, sc.ratio_min) * mu_s, p_.pad.restitution_max};
  }
  Surface nominal_surface(const Scene& sc, double mu) const {
    const double e = p_.pad.restitution_min && p_.pad.restitution_max
                         ? 0.5 * (*p_.pad.restitution_min + *p_.pad.restitution_max)
                         : NAN;
    return Surface{mu, std::min(kMaxKineticRatio, 0.5 * (sc.ratio_min + sc.ratio_max)) * mu,
                   std::isnan(e) ? std::optional<double>{} : std::optional<double>{e}};
  }

  SimulationResult run(const RigidBody& body, const Surface& s, const GroundMotion& m, SimulationOptions so) {
    ++sims_;
    return simulate(body, s, m, so);
  }

  // The upper limits (rocking / theta, acceleration) at the high corner; "" when they hold.
  // A run that ends in a numerical failure or the event cap counts as failing (conservative).
  std::string upper_violation(const Scene& sc, const GroundMotion& m, double mu) {
    SimulationOptions so = o_.simulation;
    so.histories.clear();
    so.record_events = false;
    so.stop_on_overturn = true;
    // "No uplift at all" is answered at the first uplift; a theta limit needs the rocking.
    so.stop_at_first_uplift = !p_.limits.max_theta_over_alpha.has_value();
    const SimulationResult r = run(sc.body, rock_surface(sc, mu), m, so);
    return upper_violation(r);
  }
  std::string upper_violation(const SimulationResult& r) const {
    if (r.termination == Termination::NumericalFailure || r.termination == Termination::EventCapReached) {
      ++failures_;
      return "numerical_failure";
    }
    if (!p_.limits.max_theta_over_alpha) {
      if (!std::isnan(r.first_uplift_time_s) || r.overturned) return "uplift";
    } else if (r.overturned || r.max_theta_over_alpha > *p_.limits.max_theta_over_alpha) {
      return "theta_over_alpha";
    }
    if (p_.limits.max_abs_acceleration_mps2 && r.peak_abs_acceleration_mps2 > *p_.limits.max_abs_acceleration_mps2) {
      return "acceleration";
    }
    return "";
  }

  // The clearance needs only the summary: the solver reports the excursions to either side
  // exactly (at the stick events), so no history is recorded.
  SimulationOptions slide_options() const {
    SimulationOptions so = o_.simulation;
    so.record_events = false;
    so.stop_on_overturn = true;
    so.stop_at_first_uplift = false;
    so.histories.clear();
    return so;
  }
  // Worst slide beyond the clearance: > 0 means the clearance is exceeded (m).
  double slide_excess(const Scene& sc, const SimulationResult& r) const {
    if (r.termination == Termination::NumericalFailure || r.termination == Termination::EventCapReached) {
      ++failures_;
      return kInf;
    }
    return std::max(r.max_slide_right - sc.clearance_right_m, r.max_slide_left - sc.clearance_left_m);
  }
  bool slide_fails(const Scene& sc, const GroundMotion& m, double mu) {
    return slide_excess(sc, run(sc.body, slide_surface(sc, mu), m, slide_options())) > 0.0;
  }
  // The largest excursions to the right (x > 0) and to the left at the low corner, m.
  std::pair<double, double> worst_slide(const Scene& sc, const GroundMotion& m, double mu) {
    const SimulationResult r = run(sc.body, slide_surface(sc, mu), m, slide_options());
    return {r.max_slide_right, r.max_slide_left};
  }

  std::vector<double> grid() const {
    const int n = std::max(2, o_.scan_points);
    std::vector<double> g(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      g[static_cast<std::size_t>(k)] = p_.mu_s_min * std::pow(p_.mu_s_max / p_.mu_s_min, double(k) / (n - 1));
    }
    return g;
  }

  detail::Bracket polish(const std::function<bool(double)>& fails, double ok, double fail) {
    return detail::polish_bracket(fails, {ok, fail, 0}, o_.mu_tol, o_.polish == BoundPolish::NloptDirect,
                                  o_.polish_max_evaluations);
  }

  // Eq. 3.2 with the apparent gravity g + a_v(t): uplift whenever the demand ratio exceeds b/h
  // (docs/recommend.md). The narrower side's b/h is the one that lifts first.
  bool enlarged_uplift(const Scene& sc, std::size_t i) const {
    const double gamma = std::min(sc.body.half_width_left_m, sc.body.half_width_right_m) / sc.body.cg_height_m;
    return enlarged_criterion_uplift(gamma, gamma, peak_demand_ratio(sc.motions[i], o_.simulation.gravity_mps2));
  }
  bool is_harmonic(std::size_t i) const { return i < p_.harmonic.size() && p_.harmonic[i]; }

  // The rigid body cannot lift off under motion i at any friction, so the upper limits hold without
  // a simulation: at rest a corner unloads only when h |a_h| > b_c (g + a_v), and while it slides
  // the friction force mu_k N <= mu_s N < m |a_h| <= D N (it slides only when |a_h| > mu_s (g + a_v))
  // is below the b_min / h N that would lift it (Shenton 1996 for the block; the moment balance
  // holds for any rigid body). Hence D < b_min / h: no uplift, no rocking, no overturn. An
  // acceleration limit still needs the simulation.
  bool cannot_lift(const Scene& sc, std::size_t i) const {
    if (p_.limits.max_abs_acceleration_mps2) return false;
    const double b_min = std::min(sc.body.half_width_left_m, sc.body.half_width_right_m);
    return peak_demand_ratio(sc.motions[i], o_.simulation.gravity_mps2) < b_min / sc.body.cg_height_m;
  }

  // The limit that closes motion i at every friction by geometry alone: "safeguard" (D above
  // b_eff / (FS h)), "enlarged_slide_rock" (rigid criterion with eq. 3.2, harmonic motions), or "".
  // One pass over the samples; nothing is simulated.
  std::string geometric_closure(const Scene& sc, std::size_t i) const {
    if (p_.criterion == UpliftCriterion::Safeguard) {
      const double d = peak_demand_ratio(sc.motions[i], o_.simulation.gravity_mps2);
      return sc.demand_factor * d > safeguard_limit_ratio(sc.body, p_.safeguard) ? "safeguard" : "";
    }
    if (p_.limits.enlarged_slide_rock && is_harmonic(i) && enlarged_uplift(sc, i)) return "enlarged_slide_rock";
    return "";
  }

  // The bounds of motion i. hint: the nominal bounds, to start near them (sensitivity runs);
  // without a hint, the coarse scan over the whole range.
  // need_rigid: also the rigid model's bounds of a motion that geometry closes (for the rigid
  // window); otherwise such a motion costs no simulation.
  MotionBounds bounds(const Scene& sc, std::size_t i, const MotionBounds* hint, bool need_rigid) {
    const GroundMotion& m = sc.motions[i];
    MotionBounds b;
    const std::string closed = geometric_closure(sc, i);
    if (!closed.empty() && !need_rigid) {
      b.rock_ok = -kInf;
      b.rock_limit = closed;
      b.slide_ok = kInf;
      b.rigid_rock_ok = NAN;
      return b;
    }
    // Apply the geometric closure on every return path below (the rigid bounds are kept).
    auto close = [&](MotionBounds r) {
      if (!closed.empty()) {
        r.rock_ok = -kInf;
        r.rock_limit = closed;
      }
      return r;
    };
    std::string limit_seen;
    auto rock_fails = [&](double mu) {
      const std::string v = upper_violation(sc, m, mu);
      if (!v.empty()) limit_seen = v;
      return !v.empty();
    };
    auto record_rock = [&](double ok, double fail) {
      const detail::Bracket br = polish(rock_fails, ok, fail);
      b.rock_ok = br.ok;
      b.evaluations += br.evaluations;
      // The limit named is the one broken at the failing end of the final bracket.
      b.rock_limit = upper_violation(sc, m, br.fail);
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
    auto slide_fail = [&](double mu) { return slide_fails(sc, m, mu); };
    auto record_slide = [&](double ok, double fail) {
      const detail::Bracket br = polish(slide_fail, ok, fail);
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

  std::vector<MotionBounds> all_bounds(const Scene& sc, const std::vector<MotionBounds>* hints,
                                       const std::vector<bool>* only, const std::string& stage,
                                       bool need_rigid = false) {
    std::vector<MotionBounds> out(sc.motions.size());
    std::atomic<std::size_t> done{0};
    detail::parallel_for(sc.motions.size(), o_.threads, [&](std::size_t i) {
      // The geometric closure is re-evaluated for every motion of every scene (a varied intensity
      // or size moves D or b_eff across the limit); a nominally closed motion is re-solved.
      const bool hint_closed = hints && (*hints)[i].rock_ok == -kInf &&
                               ((*hints)[i].rock_limit == "safeguard" || (*hints)[i].rock_limit == "enlarged_slide_rock");
      if (only && !(*only)[i] && hints && !hint_closed) {
        out[i] = (*hints)[i];
        const std::string closed = geometric_closure(sc, i);
        if (!closed.empty()) {
          out[i].rock_ok = -kInf;
          out[i].rock_limit = closed;
        }
      } else {
        out[i] = bounds(sc, i, hints ? &(*hints)[i] : nullptr, need_rigid);
      }
      progress(stage, double(++done) / double(sc.motions.size()));
    });
    return out;
  }

  int allowed_failures() const {
    const int n = static_cast<int>(p_.motions.size());
    const int required = static_cast<int>(std::ceil(p_.required_fraction * n - 1e-9));
    return n - std::clamp(required, 1, n);
  }

  Window window(const std::vector<MotionBounds>& bs) const {
    const int m = allowed_failures();
    Window w;
    auto fails_count = [&](double mu, bool upper_only) {
      int c = 0;
      for (const auto& b : bs) c += (mu > b.rock_ok || (!upper_only && mu < b.slide_ok)) ? 1 : 0;
      return c;
    };
    std::vector<double> pts{p_.mu_s_min, p_.mu_s_max};
    for (const auto& b : bs) {
      for (double x : {b.rock_ok, b.slide_ok}) {
        if (std::isfinite(x) && x > p_.mu_s_min && x < p_.mu_s_max) pts.push_back(x);
      }
    }
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    // Upper limits alone: the largest mu where at most m motions break them (fail sets are
    // (rock_ok, inf), so the set is [mu_s_min, x]).
    for (std::size_t k = pts.size(); k-- > 0;) {
      if (fails_count(pts[k], true) <= m) {
        w.upper_only_hi = pts[k];
        break;
      }
    }
    if (!std::isnan(w.upper_only_hi)) {
      for (std::size_t i = 0; i < bs.size(); ++i) {
        if (bs[i].rock_ok == w.upper_only_hi) w.upper_only_motion = static_cast<int>(i);
      }
    } else {
      // Fails at the bottom: the motion with the lowest bound is the one to name.
      double lowest = kInf;
      for (std::size_t i = 0; i < bs.size(); ++i) {
        if (bs[i].rock_ok <= lowest) {
          lowest = bs[i].rock_ok;
          w.upper_only_motion = static_cast<int>(i);
        }
      }
    }
    // Maximal runs of feasible breakpoints and segments; the widest (in log mu) wins.
    double best = -1.0;
    std::size_t k = 0;
    while (k < pts.size()) {
      if (fails_count(pts[k], false) > m) {
        ++k;
        continue;
      }
      std::size_t j = k;
      while (j + 1 < pts.size() && fails_count(std::sqrt(pts[j] * pts[j + 1]), false) <= m &&
             fails_count(pts[j + 1], false) <= m) {
        ++j;
      }
      const double width = std::log(pts[j] / pts[k]);
      if (width > best) {
        best = width;
        w.lo = pts[k];
        w.hi = pts[j];
      }
      k = j + 1;
    }
    if (best < 0) return w;
    w.feasible = (w.hi - w.lo) >= o_.mu_tol;
    for (std::size_t i = 0; i < bs.size(); ++i) {
      if (bs[i].rock_ok == w.hi) {
        w.hi_motion = static_cast<int>(i);
        w.hi_limit = bs[i].rock_limit;
      }
      if (bs[i].slide_ok == w.lo) {
        w.lo_motion = static_cast<int>(i);
        w.lo_limit = "clearance";
      }
    }
    if (w.hi_motion < 0) w.hi_limit = "search_bound";
    if (w.lo_motion < 0) w.lo_limit = "search_bound";
    return w;
  }

  // Counts motions breaking the upper (or the sliding) limit at mu, by direct simulation.
  int count_failures(const Scene& sc, double mu, bool upper) {
    std::vector<int> f(sc.motions.size(), 0);
    detail::parallel_for(sc.motions.size(), o_.threads, [&](std::size_t i) {
      if (upper) {
        f[i] = !geometric_closure(sc, i).empty() || !upper_violation(sc, sc.motions[i], mu).empty() ? 1 : 0;
      } else {
        f[i] = slide_fails(sc, sc.motions[i], mu) ? 1 : 0;
      }
    });
    int c = 0;
    for (int x : f) c += x;
    return c;
  }

  WindowBound confirm(const Scene& sc, double mu, int motion, const std::string& limit, bool upper) {
    WindowBound wb;
    wb.mu_s = mu;
    wb.motion = motion;
    wb.limit = limit;
    if (motion < 0) {
      wb.confirmed = true;  // the search range closes it: nothing to confirm
      wb.inside_mu_s = wb.outside_mu_s = mu;
      return wb;
    }
    const int m = allowed_failures();
    const double tol = o_.mu_tol;
    wb.inside_mu_s = upper ? mu - tol : mu + tol;
    wb.outside_mu_s = upper ? mu + 2 * tol : mu - 2 * tol;
    wb.confirmed = count_failures(sc, wb.inside_mu_s, upper) <= m && count_failures(sc, wb.outside_mu_s, upper) > m;
    return wb;
  }

  MotionCheck check(const Scene& sc, std::size_t i, double mu, SimulationResult* rock_result) {
    SimulationOptions so = o_.simulation;
    so.stop_on_overturn = true;
    so.stop_at_first_uplift = false;
    so.histories.clear();
    so.record_events = false;
    const SimulationResult hi = run(sc.body, rock_surface(sc, mu), sc.motions[i], so);
    const SimulationResult lo = run(sc.body, slide_surface(sc, mu), sc.motions[i], slide_options());
    auto severity = [](const SimulationResult& r) {
      if (r.overturned) return 5;
      if (r.time_in_mode.flight > 0) return 4;
      if (r.time_in_mode.slide_rock > 0) return 3;
      if (r.time_in_mode.rock > 0) return 2;
      if (r.time_in_mode.slide > 0) return 1;
      return 0;
    };
    static const char* names[] = {"rest", "slide", "rock", "slide_rock", "flight", "overturned"};
    MotionCheck c;
    c.mode_reached = names[std::max(severity(hi), severity(lo))];
    c.max_slide_m = std::max(lo.max_abs_slide, hi.max_abs_slide);
    c.max_slide_left_m = std::max(lo.max_slide_left, hi.max_slide_left);
    c.max_slide_right_m = std::max(lo.max_slide_right, hi.max_slide_right);
    c.max_theta_over_alpha = std::max(hi.max_theta_over_alpha, lo.max_theta_over_alpha);
    c.peak_abs_acceleration_mps2 = std::max(hi.peak_abs_acceleration_mps2, lo.peak_abs_acceleration_mps2);
    c.passes = upper_violation(hi).empty() && geometric_closure(sc, i).empty() && slide_excess(sc, lo) <= 0.0;
    if (rock_result) *rock_result = hi;
    return c;
  }

  FrictionCurve curves(const Scene& sc) {
    FrictionCurve fc;
    const int n = o_.curve_points;
    for (int k = 0; k < n; ++k) {
      fc.mu_s.push_back(p_.mu_s_min * std::pow(p_.mu_s_max / p_.mu_s_min, double(k) / std::max(1, n - 1)));
    }
    const std::size_t nm = sc.motions.size();
    fc.max_theta_over_alpha.assign(nm, std::vector<double>(fc.mu_s.size()));
    fc.max_slide_m.assign(nm, std::vector<double>(fc.mu_s.size()));
    SimulationOptions so = o_.simulation;
    so.stop_on_overturn = true;
    so.stop_at_first_uplift = false;
    so.histories.clear();
    so.record_events = false;
    std::atomic<std::size_t> done{0};
    const std::size_t total = nm * fc.mu_s.size();
    detail::parallel_for(total, o_.threads, [&](std::size_t t) {
      const std::size_t i = t / fc.mu_s.size(), k = t % fc.mu_s.size();
      const SimulationResult r = run(sc.body, nominal_surface(sc, fc.mu_s[k]), sc.motions[i], so);
      fc.max_theta_over_alpha[i][k] = r.max_theta_over_alpha;
      fc.max_slide_m[i][k] = r.max_abs_slide;
      progress("curves", double(++done) / double(total));
    });
    return fc;
  }

  // The bounds of every motion for the object on a plate (scene `plated`), reusing the object's
  // clearance bound where that is exact: when the plate cannot lift (cannot_lift) and every
  // slide run of the object's search had mu_s (1 - scatter) below b_min / h, neither body lifts
  // in those runs, and a body that does not lift slides as a point mass, whatever its geometry;
  // so the same runs would give the same bound. Other motions are solved, warm-started.
  std::vector<MotionBounds> plate_bounds(const Scene& object, const std::vector<MotionBounds>& own, const Scene& plated) {
    std::vector<MotionBounds> out(own.size());
    std::vector<bool> solve(own.size(), false);
    const double b_min = std::min(object.body.half_width_left_m, object.body.half_width_right_m);
    for (std::size_t i = 0; i < own.size(); ++i) {
      const double top = std::min(p_.mu_s_max, own[i].rigid_rock_ok);
      const bool pure_sliding = std::isfinite(top) && top * (1 - p_.pad.mu_s_scatter) < b_min / object.body.cg_height_m;
      if (own[i].slide_ok != kInf && pure_sliding && cannot_lift(plated, i) && geometric_closure(plated, i).empty()) {
        out[i].rock_ok = out[i].rigid_rock_ok = kInf;
        out[i].slide_ok = own[i].slide_ok;
      } else {
        solve[i] = true;
      }
    }
    detail::parallel_for(own.size(), o_.threads, [&](std::size_t i) {
      if (solve[i]) out[i] = bounds(plated, i, &own[i], false);
    });
    return out;
  }

  // The smallest base-plate half-width in [lo, hi] that opens the window (nullopt: none does).
  std::optional<double> plate_needed(const Scene& sc, double lo, double hi) {
    auto opens = [&](double bp) {
      Scene s2 = sc;
      s2.body = on_base_plate(sc.body, bp);
      return window(all_bounds(s2, nullptr, nullptr, "base_plate")).feasible;
    };
    if (!opens(hi)) return std::nullopt;
    if (opens(lo)) return lo;
    return narrowest_opening(lo, hi, o_.base_plate_tol_m, opens);
  }

  // One plate half-width evaluated: its bounds, window and objective (-inf when infeasible).
  struct PlateEval {
    double b = NAN;
    std::vector<MotionBounds> bounds;
    Window w;
    double margin = -kInf, objective = -kInf;
  };

  // Chooses the plate half-width together with mu_s (docs/recommend.md "Base plate"): a grid of
  // base_plate_points widths (each warm-started from the nearest plate's bounds), bisection for
  // the narrowest plate that opens the window, then a branch and bound by bisection to
  // base_plate_tol. Ties within the margin's resolution (mu_tol / mu_s) go to the narrower plate.
  // Returns nullopt when no plate in range opens the window; *evaluated counts window solves.
  std::optional<std::pair<PlateEval, PlateDesign>> design_plate(const Scene& sc, int* evaluated) {
    const BasePlate& bp = *p_.base_plate;
    const double lower = std::max(bp.min_half_width_m, std::min(sc.body.half_width_left_m, sc.body.half_width_right_m));
    const double upper = std::max(bp.max_half_width_m, lower);
    const double span = upper - lower;
    auto u_of = [&](double b) { return span > 0 ? (b - lower) / span : 0.0; };
    std::vector<PlateEval> seen;  // every evaluation, for hints and the final choice
    auto eval = [&](double b) -> const PlateEval& {
      const std::vector<MotionBounds>* hint = nullptr;
      double nearest = kInf;
      for (const auto& e : seen) {
        if (std::abs(e.b - b) < nearest) {
          nearest = std::abs(e.b - b);
          hint = &e.bounds;
        }
      }
      PlateEval e;
      e.b = b;
      Scene s2 = sc;
      s2.body = on_base_plate(sc.body, b);
      if (p_.criterion == UpliftCriterion::Safeguard && o_.sensitivity) s2.demand_factor = 1 + o_.sensitivity_step;
      // Progress per window solve ("plate 7": the seventh plate width tried).
      e.bounds = all_bounds(s2, hint, nullptr, "plate " + std::to_string(*evaluated + 1));
      e.w = window(e.bounds);
      if (e.w.feasible) {
        e.margin = 1 - std::sqrt(e.w.lo / e.w.hi);
        e.objective = e.margin - bp.cost_weight * u_of(b);
      }
      ++*evaluated;
      seen.push_back(std::move(e));
      return seen.back();
    };
    // a is preferred to c: a larger objective beyond the margin's resolution, or a tie and narrower.
    auto better = [&](const PlateEval& a, const PlateEval& c) {
      if (!std::isfinite(a.objective)) return false;
      if (!std::isfinite(c.objective)) return true;
      const double res = o_.mu_tol / std::min(std::sqrt(a.w.lo * a.w.hi), std::sqrt(c.w.lo * c.w.hi));
      if (std::abs(a.objective - c.objective) <= res) return a.b < c.b;
      return a.objective > c.objective;
    };

    const int k_n = span > 0 ? o_.base_plate_points : 1;  // validate(): >= 2
    std::vector<double> grid_b;
    for (int k = 0; k < k_n; ++k) grid_b.push_back(k_n == 1 ? lower : lower + span * double(k) / (k_n - 1));
    int first_ok = -1;
    for (int k = 0; k < k_n; ++k) {
      if (eval(grid_b[static_cast<std::size_t>(k)]).w.feasible && first_ok < 0) first_ok = k;
    }
    if (first_ok < 0) return std::nullopt;
    // The narrowest plate that opens the window (a closed, c open).
    double edge = grid_b[static_cast<std::size_t>(first_ok)];
    if (first_ok > 0) {
      edge = narrowest_opening(grid_b[static_cast<std::size_t>(first_ok - 1)], edge, o_.base_plate_tol_m,
                               [&](double b) { return eval(b).w.feasible; });
    }
    // Branch and bound on the cells between evaluated plates. A wider plate lifts later, so the
    // margin does not decrease with b_p and on a cell [a, c] J <= margin(c) - w u(a). A cell is
    // split at its midpoint while that bound could beat the best J beyond the margin's
    // resolution, or tie it with a narrower plate; the cell with the largest bound goes first.
    auto best_of = [&] {
      const PlateEval* best = nullptr;
      for (const auto& e : seen) {
        if (!best || better(e, *best)) best = &e;
      }
      return *best;
    };
    constexpr int kMaxPlateWindows = 80;  // hang guard: every window is N x ~25 simulations
    while (*evaluated < kMaxPlateWindows) {
      std::sort(seen.begin(), seen.end(), [](const PlateEval& x, const PlateEval& y) { return x.b < y.b; });
      const PlateEval best = best_of();
      const double res = o_.mu_tol / std::sqrt(best.w.lo * best.w.hi);
      double split_at = NAN, top = -kInf;
      for (std::size_t k = 0; k + 1 < seen.size(); ++k) {
        const PlateEval &a = seen[k], &c = seen[k + 1];
        if (c.b - a.b <= o_.base_plate_tol_m || !c.w.feasible) continue;
        const double bound = c.margin - bp.cost_weight * u_of(a.b);
        const bool may_beat = bound > best.objective + res;
        const bool may_tie_narrower = bound >= best.objective - res && a.b < best.b;
        if ((may_beat || may_tie_narrower) && bound > top) {
          top = bound;
          split_at = 0.5 * (a.b + c.b);
        }
      }
      if (std::isnan(split_at)) break;
      eval(split_at);
    }
    PlateEval chosen = best_of();
    PlateDesign d;
    d.half_width_m = chosen.b;
    d.lower_m = lower;
    d.upper_m = upper;
    d.cost_weight = bp.cost_weight;
    d.normalised_width = u_of(chosen.b);
    d.margin = chosen.margin;
    d.cost = bp.cost_weight * d.normalised_width;
    d.objective = chosen.objective;
    d.narrowest_feasible_half_width_m = edge;
    d.tol_m = o_.base_plate_tol_m;
    d.windows_evaluated = *evaluated;
    for (const auto& e : seen) {
      if (e.b >= chosen.b) continue;
      for (const auto& b : e.bounds) {
        d.set_by_enlarged_criterion |= b.rock_limit == "enlarged_slide_rock" || b.rock_limit == "safeguard";
      }
    }
    return std::make_pair(std::move(chosen), d);
  }

  const RecommendProblem& p_;
  const RecommendOptions& o_;
  std::atomic<long> sims_{0};
  mutable std::atomic<long> failures_{0};
  std::mutex progress_mutex_;
};

Scene scene_of(const RecommendProblem& p) {
  return Scene{p.body, p.motions, p.clearance_left_m, p.clearance_right_m, p.pad.mu_k_ratio_min, p.pad.mu_k_ratio_max};
}

RigidBody scaled_body(RigidBody b, double k) {
  b.half_width_left_m *= k;
  b.half_width_right_m *= k;
  b.cg_height_m *= k;
  b.top_height_m *= k;
  b.inertia_cg_kgm2 *= k * k;
  return b;
}

// Aspect ratio b/h scaled by k at fixed height: the widths change, and the inertia by the
// width term of a block's m (b^2 + h^2) / 3.
RigidBody widened_body(RigidBody b, double k) {
  const double bl = b.half_width_left_m, br = b.half_width_right_m;
  b.half_width_left_m *= k;
  b.half_width_right_m *= k;
  const double mean_old = 0.5 * (bl + br), mean_new = k * mean_old;
  b.inertia_cg_kgm2 += b.mass_kg * (mean_new * mean_new - mean_old * mean_old) / 3.0;
  return b;
}

}  // namespace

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
  if (!(p.required_fraction > 0 && p.required_fraction <= 1)) bad("pad.requirement", "fraction must be in (0, 1]");
  const auto& u = p.pad;
  if (!(u.mu_s_scatter >= 0 && u.mu_s_scatter < 1)) bad("pad.scatter", "must be in [0, 1)");
  if (!(u.mu_k_ratio_min > 0 && u.mu_k_ratio_min <= u.mu_k_ratio_max && u.mu_k_ratio_max <= 1)) {
    bad("pad.mu_k_ratio", "must satisfy 0 < min <= max <= 1");
  }
  if (u.restitution_min.has_value() != u.restitution_max.has_value()) bad("pad.restitution", "give both ends");
  if (u.restitution_min && !(*u.restitution_min >= 0 && *u.restitution_min <= *u.restitution_max && *u.restitution_max <= 1)) {
    bad("pad.restitution", "must satisfy 0 <= min <= max <= 1");
  }
  if (p.limits.max_theta_over_alpha && !(*p.limits.max_theta_over_alpha > 0 && *p.limits.max_theta_over_alpha < 10)) {
    bad("limits.max_theta_over_alpha", "must be in (0, 10)");
  }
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
  if (!(sg.safety_factor >= 1 && sg.safety_factor <= 10)) bad("criterion.safety_factor", "must be in [1, 10]");
  if (!(sg.footprint_loss_m >= 0) || !std::isfinite(sg.footprint_loss_m)) bad("criterion.footprint_loss", "must be >= 0 (m)");
  if (!(sg.footprint_loss_fraction >= 0 && sg.footprint_loss_fraction < 1)) {
    bad("criterion.footprint_loss.fraction", "must be in [0, 1)");
  }
  if (p.criterion == UpliftCriterion::Safeguard && !(effective_half_width(p.body, sg) > 0)) {
    bad("criterion.footprint_loss", "leaves no footprint: it must be smaller than the narrower half-width " +
                                        fmt(std::min(p.body.half_width_left_m, p.body.half_width_right_m)) + " m");
  }
  if (o.scan_points < 2) bad("options.scan_points", "must be >= 2");
  if (!(o.uncapped_lower_margin >= 0 && o.uncapped_lower_margin < 0.9)) {
    bad("options.uncapped_lower_margin", "must be in [0, 0.9)");
  }
  if (!(o.mu_tol > 0 && o.mu_tol < 0.1)) bad("options.mu_tol", "must be in (0, 0.1)");
  if (o.polish_max_evaluations < 0) bad("options.polish_max_evaluations", "must be >= 0");
  if (!(o.sensitivity_step > 0 && o.sensitivity_step < 0.5)) bad("options.sensitivity_step", "must be in (0, 0.5)");
  if (!(o.sensitivity_band >= 1)) bad("options.sensitivity_band", "must be >= 1");
  if (o.curve_points < 0 || o.curve_points > 400) bad("options.curve_points", "must be in [0, 400]");
  if (!(o.base_plate_tol_m > 0)) bad("options.base_plate_tol", "must be positive");
  if (o.base_plate_points < 2 || o.base_plate_points > 100) bad("options.base_plate_points", "must be in [2, 100]");
  validate(o.simulation);
}

std::string Recommendation::brief_report() const {
  std::ostringstream os;
  if (feasible) {
    if (base_plate) os << "base plate half-width " << fmt(base_plate->half_width_m) << " m, ";
    os << "mu_s = " << fmt(recommended_mu_s) << " (window " << fmt(mu_lo) << " .. " << fmt(mu_hi) << ", "
       << simulations << " simulations, " << fmt(wall_time_s, 2) << " s)";
  } else {
    os << "infeasible: " << reason;
  }
  return os.str();
}

namespace {

// Where the recommendation sits in [lo, hi] (docs/recommend.md "Recommendation"). Capped above by
// a motion: equal log margins to both ends (friction errors are multiplicative). Not capped (hi is
// only the search bound): the lowest friction with lower_margin above lo, which does not move with
// the search range; the geometric mean only when that point is beyond the range.
std::pair<double, std::string> place_in(double lo, double hi, bool capped, double lower_margin) {
  if (capped) return {std::sqrt(lo * hi), "geometric_mean"};
  const double mu = lo / (1 - lower_margin);
  if (mu <= hi) return {mu, "lowest_with_margin"};
  return {std::sqrt(lo * hi), "search_bound_mean"};
}

FrictionWindow friction_window(const Window& w) {
  FrictionWindow f;
  f.feasible = w.feasible;
  f.mu_lo = w.lo;
  f.mu_hi = w.hi;
  f.lower_motion = w.lo_motion;
  f.upper_motion = w.hi_motion;
  f.lower_limit = w.lo_limit;
  f.upper_limit = w.hi_limit;
  return f;
}

std::string row_name(const SensitivityRow& row) {
  std::ostringstream os;
  os << row.input << (row.change >= 0 ? "+" : "") << row.change;
  return os.str();
}

// The motions that must pass, by D: the (m+1)-th largest demand ratio is the one a plate must
// withstand when m motions may fail.
std::size_t governing_by_demand(const std::vector<double>& demand, int allowed_failures) {
  std::vector<std::size_t> order(demand.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return demand[a] > demand[b]; });
  return order[std::min(static_cast<std::size_t>(std::max(0, allowed_failures)), order.size() - 1)];
}

}  // namespace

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

Recommendation recommend(const RecommendProblem& problem, const RecommendOptions& options) {
  validate(problem, options);
  // Two horizontal components or two footprint axes: planar problems per axis (recommend_orient.cpp).
  if (detail::needs_orientations(problem)) return detail::recommend_oriented(problem, options);
  const auto t0 = std::chrono::steady_clock::now();
  Recommender rc(problem, options);
  Scene scene = scene_of(problem);
  const std::size_t n = problem.motions.size();
  const bool safeguard = problem.criterion == UpliftCriterion::Safeguard;

  Recommendation out;
  out.mu_tol = options.mu_tol;
  out.required_motions = static_cast<int>(n) - rc.allowed_failures();
  out.uplift_criterion = problem.criterion;
  out.safeguard = problem.safeguard;

  // With a base plate the plate half-width is chosen first (with its window); everything below
  // (confirmation, re-simulation, sensitivity, curves) is then for the object on that plate.
  std::vector<MotionBounds> bs;
  Window w;
  int plate_windows = 0;
  if (problem.base_plate) {
    if (auto design = rc.design_plate(scene, &plate_windows)) {
      scene.body = on_base_plate(problem.body, design->second.half_width_m);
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
  auto name_of = [&](int i) { return i >= 0 ? problem.motions[static_cast<std::size_t>(i)].name : std::string("-"); };
  out.safeguard_limit_ratio = safeguard_limit_ratio(scene.body, problem.safeguard);
  {
    std::vector<MotionBounds> rigid = bs;
    for (auto& b : rigid) {
      b.rock_ok = b.rigid_rock_ok;
      b.rock_limit = b.rigid_rock_limit;
    }
    out.rigid_window = friction_window(rc.window(rigid));
  }

  out.per_motion.resize(n);
  std::vector<double> demand(n);
  bool enlarged_changed = false;
  int closed_by_safeguard = 0;
  for (std::size_t i = 0; i < n; ++i) {
    MotionOutcome& mo = out.per_motion[i];
    mo.name = problem.motions[i].name;
    for (double a : problem.motions[i].accel_h_mps2) mo.pga_mps2 = std::max(mo.pga_mps2, std::abs(a));
    mo.demand_ratio = demand[i] = peak_demand_ratio(problem.motions[i], options.simulation.gravity_mps2);
    mo.above_safeguard_limit = mo.demand_ratio > out.safeguard_limit_ratio;
    if (safeguard && mo.above_safeguard_limit) ++closed_by_safeguard;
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
  // With a plate, eq. 3.2 may have ruled out the narrower plates though not the chosen one.
  if (out.base_plate && out.base_plate->set_by_enlarged_criterion) enlarged_changed = true;
  out.criterion = safeguard ? "safeguard" : enlarged_changed ? "enlarged_slide_rock" : "rigid";
  const double step = options.sensitivity ? options.sensitivity_step : 0.0;

  if (w.feasible) {
    out.feasible = true;
    out.termination = RecommendTermination::Feasible;
    out.mu_lo = w.lo;
    out.mu_hi = w.hi;
    std::tie(out.recommended_mu_s, out.placement) =
        place_in(w.lo, w.hi, w.hi_motion >= 0, options.uncapped_lower_margin);
    rc.progress("confirm", 0.0);
    out.upper = rc.confirm(scene, w.hi, w.hi_motion, w.hi_limit, true);
    out.lower = rc.confirm(scene, w.lo, w.lo_motion, w.lo_limit, false);
    for (const auto& pad : problem.catalogue) {
      if (pad.purchasable && pad.mu_s_min >= w.lo && pad.mu_s_max <= w.hi) out.pads.push_back(pad);
    }
  } else if (safeguard && closed_by_safeguard > rc.allowed_failures()) {
    // Friction cannot help: the safeguard criterion lifts the object at any mu_s. The answer is
    // the plate (sized in closed form), a restraint, or an isolator.
    out.feasible = false;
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
    out.message = "No pad friction alone works: " + out.reason + ". What would: " + [&] {
      std::string s;
      for (std::size_t r = 0; r < out.remedies.size(); ++r) s += (r ? "; or " : "") + out.remedies[r];
      return s;
    }() + ".";
  } else {
    out.feasible = false;
    out.termination = RecommendTermination::Infeasible;
    std::ostringstream why;
    if (std::isnan(w.upper_only_hi)) {
      const int i = w.upper_only_motion;
      why << "no friction in [" << fmt(problem.mu_s_min) << ", " << fmt(problem.mu_s_max) << "] keeps it from "
          << (bs[static_cast<std::size_t>(i)].rock_limit == "acceleration" ? "exceeding the acceleration limit"
                                                                            : "rocking")
          << ": motion " << name_of(i) << " breaks the limit \"" << bs[static_cast<std::size_t>(i)].rock_limit
          << "\" even at mu_s = " << fmt(problem.mu_s_min);
      out.upper.mu_s = problem.mu_s_min;
      out.upper.motion = i;
      out.upper.limit = bs[static_cast<std::size_t>(i)].rock_limit;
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
                                             bs[static_cast<std::size_t>(w.upper_only_motion)].rock_limit + "\""
                                       : std::string("the search range ends"))
          << ", and at that friction motion " << problem.motions[gov].name << " slides " << fmt(slide) << " m"
          << (symmetric ? std::string() : right_worse ? std::string(" to the right") : std::string(" to the left"))
          << ", more than the clearance " << fmt(room) << " m";
      out.remedies.push_back(symmetric ? "a clearance of at least " + fmt(out.clearance_needed_m.value()) + " m at mu_s = " + fmt(best)
                                       : "clearances of at least " + fmt(need_l) + " m to the left and " + fmt(need_r) +
                                             " m to the right at mu_s = " + fmt(best));
      out.upper.mu_s = best;
      out.upper.motion = w.upper_only_motion;
      out.upper.limit = w.upper_only_motion >= 0 ? bs[static_cast<std::size_t>(w.upper_only_motion)].rock_limit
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
    out.message = "No pad friction works: " + out.reason + ". What would: " + [&] {
      std::string s;
      for (std::size_t r = 0; r < out.remedies.size(); ++r) s += (r ? "; or " : "") + out.remedies[r];
      return s;
    }() + ".";
  }

  if (options.sensitivity) {
    // Size and aspect ratio vary the object; a chosen plate stays as it is (it is massless, and
    // widening the plated footprint would add inertia the object does not have). Each row's scene
    // is built when it is solved (a scene holds every motion: ten stored copies cost more than
    // the rows whose motions the safeguard closes without a simulation).
    auto on_chosen_plate = [&](const RigidBody& object) {
      return out.base_plate ? on_base_plate(object, out.base_plate->half_width_m) : object;
    };
    auto variant = [&](const std::string& input, double d) {
      Scene s = scene;
      if (input == "size") s.body = on_chosen_plate(scaled_body(problem.body, 1 + d));
      if (input == "aspect_ratio") s.body = on_chosen_plate(widened_body(problem.body, 1 + d));
      if (input == "clearance") {
        s.clearance_left_m *= 1 + d;
        s.clearance_right_m *= 1 + d;
      }
      if (input == "intensity") {
        for (auto& m : s.motions) m = scaled(std::move(m), 1 + d);
      }
      if (input == "mu_k_ratio") {
        s.ratio_min = std::min(1.0, scene.ratio_min * (1 + d));
        s.ratio_max = std::min(1.0, scene.ratio_max * (1 + d));
      }
      return s;
    };
    std::vector<std::pair<std::string, double>> variants;
    for (double d : {-options.sensitivity_step, options.sensitivity_step}) {
      for (const char* input : {"size", "aspect_ratio", "clearance", "intensity", "mu_k_ratio"}) variants.emplace_back(input, d);
    }
    // Only motions near a window bound are re-solved (sensitivity_band); the rest keep theirs.
    std::vector<bool> near(n, false);
    const double lo_ref = w.feasible ? w.lo : NAN, hi_ref = w.feasible ? w.hi : w.upper_only_hi;
    for (std::size_t i = 0; i < n; ++i) {
      const double band = options.sensitivity_band;
      if (std::isfinite(bs[i].rock_ok) && (std::isnan(hi_ref) || bs[i].rock_ok <= hi_ref * band)) near[i] = true;
      if (std::isfinite(bs[i].slide_ok) && (std::isnan(lo_ref) || bs[i].slide_ok >= lo_ref / band)) near[i] = true;
    }
    for (const auto& [input, d] : variants) {
      const std::vector<MotionBounds> vb = rc.all_bounds(variant(input, d), &bs, &near, "sensitivity");
      const Window vw = rc.window(vb);
      SensitivityRow row{input, d, vw.lo, vw.hi, vw.feasible, vw.hi_limit, false};
      out.sensitivity.push_back(row);
    }
    std::stable_sort(out.sensitivity.begin(), out.sensitivity.end(),
                     [](const SensitivityRow& a, const SensitivityRow& b) { return a.input < b.input; });
  }

  // Robustness: the point that keeps the largest worst-case margin over the nominal window and
  // every row is placed, by the same rule, in their common window [max lo, min hi] (rows whose top
  // is only the search bound cap nothing). When the rows have no common window the nominal point
  // stays and the result says which rows it fails.
  if (out.feasible && !out.sensitivity.empty()) {
    double lo = w.lo, hi = w.hi_motion >= 0 ? w.hi : kInf;
    bool common = true;
    for (const auto& row : out.sensitivity) {
      if (!row.feasible) {
        common = false;
        continue;
      }
      lo = std::max(lo, row.mu_lo);
      if (row.upper_limit != "search_bound") hi = std::min(hi, row.mu_hi);
    }
    const bool capped = std::isfinite(hi);
    if (!capped) hi = std::min(w.hi, problem.mu_s_max);
    if (common && lo <= hi) {
      const auto [mu, how] = place_in(lo, hi, capped, options.uncapped_lower_margin);
      if (std::abs(mu - out.recommended_mu_s) > 0.5 * options.mu_tol) {
        out.recommended_mu_s = mu;
        out.placement = "robust_" + how;
      }
    }
  }
  if (out.feasible) {
    out.margin_upper = w.hi / out.recommended_mu_s - 1;
    out.margin_lower = 1 - w.lo / out.recommended_mu_s;
    for (auto& row : out.sensitivity) {
      row.contains_recommendation =
          row.feasible && row.mu_lo <= out.recommended_mu_s && out.recommended_mu_s <= row.mu_hi;
      if (!row.contains_recommendation) {
        out.robust = false;
        out.failing_rows.push_back(row_name(row));
      }
    }

    std::ostringstream msg;
    // A plate no wider than the object's narrower half-width changes nothing: none is needed.
    const bool plate_widens =
        out.base_plate &&
        out.base_plate->half_width_m > std::min(problem.body.half_width_left_m, problem.body.half_width_right_m);
    if (out.base_plate && !plate_widens) {
      msg << "No base plate is needed (the object's own footprint gives the best margin net of plate cost): use";
    } else if (out.base_plate) {
      msg << "Mount it on a base plate of half-width " << fmt(out.base_plate->half_width_m) << " m (total width "
          << fmt(2 * out.base_plate->half_width_m) << " m; margin " << fmt(out.base_plate->margin, 2) << " - plate cost "
          << fmt(out.base_plate->cost, 2) << ") and use";
    } else {
      msg << "Use";
    }
    std::string above;
    if (w.hi_motion >= 0) {
      above = "motion " + name_of(w.hi_motion) + " makes it " +
              (w.hi_limit == "acceleration" ? "exceed the acceleration limit" : "rock");
    } else if (safeguard) {
      above = "the search range ends; no motion reaches the safeguard limit D = " + fmt(out.safeguard_limit_ratio) +
              ", so nothing lifts it at any friction";
    } else {
      above = "the search range ends";
    }
    msg << " a pad with static friction mu_s = " << fmt(out.recommended_mu_s, 2) << " (acceptable " << fmt(w.lo, 2)
        << " to " << fmt(w.hi, 2) << "): above " << fmt(w.hi, 2) << " " << above << ", below " << fmt(w.lo, 2) << " "
        << (w.lo_motion >= 0 ? "motion " + name_of(w.lo_motion) + " slides past the clearance"
                             : std::string("the search range ends"))
        << " (" << out.required_motions << " of " << n << " motions required; pad scatter +-"
        << fmt(100 * problem.pad.mu_s_scatter, 2) << " % included).";
    if (!out.sensitivity.empty()) {
      if (out.robust) {
        msg << " It lies inside the window of every sensitivity row (+-" << fmt(100 * options.sensitivity_step, 2)
            << " %).";
      } else {
        msg << " Not robust: it lies outside the window of the sensitivity row(s)";
        for (std::size_t r = 0; r < out.failing_rows.size(); ++r) msg << (r ? ", " : " ") << out.failing_rows[r];
        msg << ".";
      }
    }
    out.message = msg.str();
  }

  // Every motion re-simulated at the reference friction: the recommendation; when infeasible the
  // best friction, or the rigid window's point when the safeguard criterion closed it, else mu_s_min.
  if (out.feasible) {
    out.reference_mu_s = out.recommended_mu_s;
  } else if (out.best_mu_s) {
    out.reference_mu_s = *out.best_mu_s;
  } else if (out.safeguard_plate && out.rigid_window.feasible) {
    out.reference_mu_s = place_in(out.rigid_window.mu_lo, out.rigid_window.mu_hi, out.rigid_window.upper_motion >= 0,
                                  options.uncapped_lower_margin).first;
  } else {
    out.reference_mu_s = problem.mu_s_min;
  }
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
  if (out.feasible) {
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
  if (out.numerical_failures > 0) {
    out.message += " " + std::to_string(out.numerical_failures) +
                   " simulations ended in a numerical failure and were counted as breaking the limit.";
  }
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

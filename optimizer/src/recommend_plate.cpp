// The base plate as a design variable: the narrowest plate that opens the window, and the plate
// chosen with mu_s by a 1-D branch and bound on margin - cost (docs/recommend.md "Base plate").
#include <algorithm>
#include <cmath>

#include "recommend_bounds.hpp"

namespace plinth::detail {
namespace {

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

}  // namespace

// The smallest base-plate half-width in [lo, hi] that opens the window (nullopt: none does).
std::optional<double> Recommender::plate_needed(const Scene& sc, double lo, double hi) {
  auto opens = [&](double bp) {
    const Scene s2 = on_base_plate(sc, bp);
    return window(all_bounds(s2, nullptr, nullptr, "base_plate")).feasible;
  };
  if (!opens(hi)) return std::nullopt;
  if (opens(lo)) return lo;
  return narrowest_opening(lo, hi, o_.base_plate_tol_m, opens);
}

// Chooses the plate half-width together with mu_s (docs/recommend.md "Base plate"): a grid of
// base_plate_points widths (each warm-started from the nearest plate's bounds), bisection for
// the narrowest plate that opens the window, then a branch and bound by bisection to
// base_plate_tol. Ties within the margin's resolution (mu_tol / mu_s) go to the narrower plate.
// Returns nullopt when no plate in range opens the window; *evaluated counts window solves.
std::optional<std::pair<PlateEval, PlateDesign>> Recommender::design_plate(const Scene& sc, int* evaluated) {
  const BasePlate& bp = *p_.base_plate;
  const double lower = std::max(bp.min_half_width_m, narrowest_half_width(sc));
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
    Scene s2 = on_base_plate(sc, b);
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
      d.set_by_enlarged_criterion |= closed_by_geometry(b.rock_limit);
    }
  }
  return std::make_pair(std::move(chosen), d);
}

}  // namespace plinth::detail

#include "recommend_window.hpp"

#include <algorithm>

namespace plinth::detail {

int allowed_failures(const RecommendProblem& problem) {
  const int n = static_cast<int>(problem.motions.size());
  const int required = static_cast<int>(std::ceil(problem.required_fraction * n - 1e-9));
  return n - std::clamp(required, 1, n);
}

WindowRule window_rule(const RecommendProblem& problem, const RecommendOptions& options) {
  return WindowRule{problem.mu_s_min, problem.mu_s_max, allowed_failures(problem), options.mu_tol};
}

Window window(const std::vector<MotionBounds>& bs, const WindowRule& rule) {
  const int m = rule.allowed_failures;
  Window w;
  auto fails_count = [&](double mu, bool upper_only) {
    int c = 0;
    for (const auto& b : bs) c += (mu > b.rock_ok || (!upper_only && mu < b.slide_ok)) ? 1 : 0;
    return c;
  };
  std::vector<double> pts{rule.mu_s_min, rule.mu_s_max};
  for (const auto& b : bs) {
    for (double x : {b.rock_ok, b.slide_ok}) {
      if (std::isfinite(x) && x > rule.mu_s_min && x < rule.mu_s_max) pts.push_back(x);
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
  w.feasible = (w.hi - w.lo) >= rule.mu_tol;
  for (std::size_t i = 0; i < bs.size(); ++i) {
    if (bs[i].rock_ok == w.hi) {
      w.hi_motion = static_cast<int>(i);
      w.hi_limit = bs[i].rock_limit;
    }
    if (bs[i].slide_ok == w.lo) {
      w.lo_motion = static_cast<int>(i);
      w.lo_limit = Limit::Clearance;
    }
  }
  if (w.hi_motion < 0) w.hi_limit = Limit::SearchBound;
  if (w.lo_motion < 0) w.lo_limit = Limit::SearchBound;
  return w;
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

// Capped above by a motion: equal log margins to both ends (friction errors are multiplicative).
// Not capped (hi is only the search bound): the lowest friction with lower_margin above lo, which
// does not move with the search range; the geometric mean only when that point is beyond the range.
std::pair<double, std::string> place_in(double lo, double hi, bool capped, double lower_margin) {
  if (capped) return {std::sqrt(lo * hi), "geometric_mean"};
  const double mu = lo / (1 - lower_margin);
  if (mu <= hi) return {mu, "lowest_with_margin"};
  return {std::sqrt(lo * hi), "search_bound_mean"};
}

}  // namespace plinth::detail

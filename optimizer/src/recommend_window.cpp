#include "recommend_window.hpp"

#include <algorithm>

namespace plinth::detail {

int allowed_failures(int n, double required_fraction) {
  const int required = static_cast<int>(std::ceil(required_fraction * n - 1e-9));
  return n - std::clamp(required, 1, n);
}

int allowed_failures(const RecommendProblem& problem) {
  return allowed_failures(static_cast<int>(problem.motions.size()), problem.required_fraction);
}

std::vector<MotionBounds> fold_by_motion(const std::vector<MotionBounds>& cases, const MotionGroups& groups,
                                         std::vector<int>* rock_case, std::vector<int>* slide_case) {
  const std::size_t n = static_cast<std::size_t>(groups.motions);
  std::vector<MotionBounds> out(n);
  std::vector<int> rock(n, -1), slide(n, -1), rigid(n, -1);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const std::size_t i = static_cast<std::size_t>(groups.motion_of_case[c]);
    const MotionBounds& b = cases[c];
    MotionBounds& f = out[i];
    if (rock[i] < 0 || b.rock_ok < f.rock_ok) {
      f.rock_ok = b.rock_ok;
      f.rock_limit = b.rock_limit;
      rock[i] = static_cast<int>(c);
    }
    if (slide[i] < 0 || b.slide_ok > f.slide_ok) {
      f.slide_ok = b.slide_ok;
      slide[i] = static_cast<int>(c);
    }
    // NaN (not computed) only where no case of the motion has a rigid bound.
    if (rigid[i] < 0 || b.rigid_rock_ok < f.rigid_rock_ok || std::isnan(f.rigid_rock_ok)) {
      f.rigid_rock_ok = b.rigid_rock_ok;
      f.rigid_rock_limit = b.rigid_rock_limit;
      rigid[i] = static_cast<int>(c);
    }
    f.evaluations += b.evaluations;
  }
  if (rock_case) *rock_case = std::move(rock);
  if (slide_case) *slide_case = std::move(slide);
  return out;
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

std::vector<bool> may_close(const std::vector<MotionBounds>& bs, double lo, double hi, int m) {
  auto fails = [](const MotionBounds& b, double mu) { return mu > b.rock_ok || mu < b.slide_ok; };
  // The failure counts are constant between breakpoints: the breakpoints in [lo, hi] and the
  // (geometric) midpoints between them cover every piece.
  std::vector<double> pts{lo, hi};
  for (const auto& b : bs) {
    for (double x : {b.rock_ok, b.slide_ok}) {
      if (x > lo && x < hi) pts.push_back(x);
    }
  }
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  for (std::size_t k = pts.size(); k-- > 1;) pts.push_back(std::sqrt(pts[k] * pts[k - 1]));
  std::vector<bool> out(bs.size(), false);
  for (double mu : pts) {
    int failing = 0;
    for (const auto& b : bs) failing += fails(b, mu) ? 1 : 0;
    for (std::size_t i = 0; i < bs.size(); ++i) {
      if (!fails(bs[i], mu) && failing >= m) out[i] = true;  // the others' count is `failing`
    }
  }
  return out;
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

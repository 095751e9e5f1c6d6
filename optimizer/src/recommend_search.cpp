#include "recommend_search.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <nlopt.hpp>

namespace plinth::detail {
namespace {

// Evaluated points in the bracket coordinate t in [0, 1] (t = 0 at `ok`, 1 at `fail`).
struct Samples {
  std::vector<std::pair<double, bool>> points;  // (t, fails)
  double fail_t = 1.0;  // smallest failing t seen
  double ok_t = 0.0;    // largest passing t below fail_t

  void add(double t, bool fails) {
    points.emplace_back(t, fails);
    if (fails && t < fail_t) {
      fail_t = t;
      ok_t = 0.0;  // re-derive: a passing point above the new failure no longer counts
      for (const auto& [s, f] : points) {
        if (!f && s < fail_t) ok_t = std::max(ok_t, s);
      }
    } else if (!fails && t < fail_t) {
      ok_t = std::max(ok_t, t);
    }
  }
};

}  // namespace

Bracket polish_bracket(const std::function<bool(double)>& fails, Bracket start, double tol, bool use_nlopt,
                       int max_evaluations) {
  const double a = start.ok, span = start.fail - start.ok;
  Samples s;
  int evaluations = 0;
  auto mu_at = [&](double t) { return a + t * span; };
  auto width = [&] { return (s.fail_t - s.ok_t) * std::abs(span); };

  if (use_nlopt && width() > tol && max_evaluations > 0) {
    std::exception_ptr failure;
    nlopt::opt opt(nlopt::GN_DIRECT_L, 1);
    opt.set_lower_bounds(std::vector<double>{0.0});
    opt.set_upper_bounds(std::vector<double>{1.0});
    opt.set_maxeval(max_evaluations);
    // Failing points score -1 + t (best: the failure nearest `ok`), passing points 1 - t, so
    // DIRECT is drawn to the sign change from both sides.
    auto objective = [&](const std::vector<double>& x) -> double {
      const double t = std::clamp(x[0], 0.0, 1.0);
      bool f = false;
      try {
        f = fails(mu_at(t));
      } catch (...) {
        failure = std::current_exception();
        opt.force_stop();
        return 0.0;
      }
      ++evaluations;
      s.add(t, f);
      if (width() <= tol) opt.force_stop();
      return f ? -1.0 + t : 1.0 - t;
    };
    using Objective = decltype(objective);
    auto trampoline = [](const std::vector<double>& x, std::vector<double>&, void* data) {
      return (*static_cast<Objective*>(data))(x);
    };
    opt.set_min_objective(trampoline, &objective);
    std::vector<double> x{0.5};
    double best = 0.0;
    try {
      opt.optimize(x, best);
    } catch (const nlopt::forced_stop&) {
      // our own stop: converged, or the objective failed (rethrown below)
    } catch (const nlopt::roundoff_limited&) {
      // a usable result: the samples so far stand
    }
    if (failure) std::rethrow_exception(failure);
  }
  // Bisection on whatever bracket is left.
  while (width() > tol) {
    const double t = 0.5 * (s.ok_t + s.fail_t);
    const bool f = fails(mu_at(t));
    ++evaluations;
    s.add(t, f);
  }
  return {mu_at(s.ok_t), mu_at(s.fail_t), start.evaluations + evaluations};
}

}  // namespace plinth::detail

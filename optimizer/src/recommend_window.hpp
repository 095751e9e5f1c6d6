#pragma once
// Internal: one motion's friction bounds, and the window they leave (a pure function of the
// bounds: nothing is simulated here).

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "plinth/optimizer/recommend.hpp"
#include "plinth/optimizer/limit.hpp"

namespace plinth::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// One motion's own bounds. Failure sets: upper limit broken for mu > rock_ok (fails within
// mu_tol above it); clearance broken for mu < slide_ok. -inf / +inf: at / beyond the search
// range (rock_ok = -inf: fails at mu_s_min already; slide_ok = +inf: no passing mu below the
// rock bound).
struct MotionBounds {
  double rock_ok = kInf;
  Limit rock_limit = Limit::None;
  double slide_ok = -kInf;
  // The simulator's bound, before the safeguard criterion or eq. 3.2 close the motion; NaN when
  // it was not computed (a closed motion in a run that needs no rigid window).
  double rigid_rock_ok = kInf;
  Limit rigid_rock_limit = Limit::None;
  int evaluations = 0;
};

struct Window {
  bool feasible = false;
  double lo = NAN, hi = NAN;
  int lo_motion = -1, hi_motion = -1;
  Limit lo_limit = Limit::None, hi_limit = Limit::None;
  double upper_only_hi = NAN;  // top of the mu range where the upper limits alone hold
  int upper_only_motion = -1;  // the motion that sets it
};

// What the window depends on besides the bounds.
struct WindowRule {
  double mu_s_min = 0.0, mu_s_max = 0.0;  // the search range
  int allowed_failures = 0;               // motions that may break a limit
  double mu_tol = 0.0;                    // a window narrower than this is not feasible
};

// How many motions may fail: n - max(1, ceil(required_fraction n)).
int allowed_failures(const RecommendProblem& problem);
WindowRule window_rule(const RecommendProblem& problem, const RecommendOptions& options);

// The widest (in log mu) friction range where at most allowed_failures motions break a limit,
// and who closes it on either side.
Window window(const std::vector<MotionBounds>& bounds, const WindowRule& rule);

// The public form of a window.
FrictionWindow friction_window(const Window& w);

// Where the recommendation sits in [lo, hi] (docs/recommend.md "Recommendation"), and how.
std::pair<double, std::string> place_in(double lo, double hi, bool capped, double lower_margin);

}  // namespace plinth::detail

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
int allowed_failures(int motions, double required_fraction);

// Several planar cases that make one motion (the orientations and axes of a pair): the motion
// fails at mu where any of its cases fails, so the requirement counts motions, not cases.
struct MotionGroups {
  std::vector<int> motion_of_case;  // the motion each case belongs to, in [0, motions)
  int motions = 0;
  // Per case (or empty): it runs along the depth axis, with the problem's depth_body.
  std::vector<bool> on_depth{};
};

// One motion's bounds from its cases': rock_ok (and rigid_rock_ok) the lowest, slide_ok the
// highest, each with the limit of the case that sets it (the first on a tie). rock_case and
// slide_case (when given) receive, per motion, the case that sets rock_ok and slide_ok (-1: none).
std::vector<MotionBounds> fold_by_motion(const std::vector<MotionBounds>& cases, const MotionGroups& groups,
                                         std::vector<int>* rock_case = nullptr, std::vector<int>* slide_case = nullptr);
WindowRule window_rule(const RecommendProblem& problem, const RecommendOptions& options);

// The widest (in log mu) friction range where at most allowed_failures motions break a limit,
// and who closes it on either side.
Window window(const std::vector<MotionBounds>& bounds, const WindowRule& rule);

// Per motion: whether one more failing case of it (a failure set (rock_ok, inf) or (-inf, slide_ok)
// of its own) could make more than allowed_failures motions fail somewhere in [lo, hi]; that is,
// whether somewhere in [lo, hi] the motion passes while allowed_failures others fail. A motion
// for which it is false (it fails throughout, or fails wherever the others already use up the
// failures allowed) cannot close the window, whatever its other cases do.
std::vector<bool> may_close(const std::vector<MotionBounds>& motions, double lo, double hi, int allowed_failures);

// The public form of a window.
FrictionWindow friction_window(const Window& w);

// Where the recommendation sits in [lo, hi] (docs/recommend.md "Recommendation"), and how.
std::pair<double, std::string> place_in(double lo, double hi, bool capped, double lower_margin);

}  // namespace plinth::detail

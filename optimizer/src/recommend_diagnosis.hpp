#pragma once
// Internal: why no friction works, and what would (an infeasible recommendation): the bound that
// closes it (Recommendation::upper / lower), the clearance or the base plate that would open it,
// as data in Recommendation::diagnosis (the sentences are the reporting layer's).

#include <vector>

#include "recommend_bounds.hpp"

namespace plinth::detail {

// The safeguard criterion lifts more motions than may fail at any friction: the plate sized in
// closed form (and its window), a restraint, or an isolator.
void diagnose_safeguard(Recommender& rc, const RecommendProblem& problem, const RecommendOptions& options,
                        const Scene& scene, const std::vector<MotionBounds>& bounds, const std::vector<double>& demand,
                        int closed_by_safeguard, Recommendation& out);

// The window is empty: an upper limit is broken at mu_s_min, or the clearance is exceeded below
// where the upper limits hold; the clearance needed there, and the base plate that would open it.
void diagnose_empty_window(Recommender& rc, const RecommendProblem& problem, const RecommendOptions& options,
                           const Scene& scene, const std::vector<MotionBounds>& bounds, const Window& w,
                           Recommendation& out);

}  // namespace plinth::detail

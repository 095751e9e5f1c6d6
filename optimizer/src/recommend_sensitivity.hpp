#pragma once
// Internal: the sensitivity table (each input varied by +-sensitivity_step, its window re-solved)
// and the robust placement of the recommendation in the rows' common window.

#include <vector>

#include "recommend_bounds.hpp"

namespace plinth::detail {

// The rows, sorted by input. Only motions whose bound lies within sensitivity_band of a window
// bound are re-solved; the rest keep their nominal bounds.
std::vector<SensitivityRow> sensitivity_rows(Recommender& rc, const RecommendProblem& problem,
                                             const RecommendOptions& options, const Scene& scene,
                                             const std::vector<MotionBounds>& bounds, const Window& w,
                                             const std::optional<PlateDesign>& plate);

// Feasible with rows: moves recommended_mu_s to the rows' common window when they have one (placement
// "robust_..."), then sets the margins, each row's contains_recommendation, robust and failing_rows.
void place_robustly(const RecommendProblem& problem, const RecommendOptions& options, const Window& w,
                    Recommendation& out);

}  // namespace plinth::detail

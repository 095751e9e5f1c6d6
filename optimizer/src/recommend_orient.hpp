#pragma once
// Internal: the orientation expansion of recommend() (docs/physics.md "Two horizontal components"). A
// problem with motion pairs, a depth profile or a given orientation becomes one planar problem
// per footprint axis, whose motions are the pairs projected onto that axis at each kept
// orientation; the planar answers are then combined (the worst orientation governs).

#include "plinth/optimizer/recommend.hpp"
#include "recommend_window.hpp"

namespace plinth::detail {

// True when recommend() must expand the problem: a pair, a depth_body or a fixed orientation.
bool needs_orientations(const RecommendProblem& problem);

// Every motion of `problem` checked at nominal mu_s as recommend() checks per_motion[].at_reference
// (the high corner for the upper limits, the low corner for the slide); rigid_uplift[i]: the high
// corner's run lifted. *simulations counts the runs.
std::vector<MotionCheck> checks_at(const RecommendProblem& problem, const RecommendOptions& options, double mu_s,
                                   std::vector<bool>* rigid_uplift, long* simulations);

// recommend() of a planar problem (no validation); groups: its motions are cases, several to a
// motion, and the requirement counts the groups' motions (nullptr: each motion alone).
Recommendation recommend_planar(const RecommendProblem& problem, const RecommendOptions& options,
                                const MotionGroups* groups);

// recommend() over the orientations; throws std::invalid_argument for what the expansion does
// not support (a required fraction below 1, a base plate with two profiles).
Recommendation recommend_oriented(const RecommendProblem& problem, const RecommendOptions& options);

}  // namespace plinth::detail

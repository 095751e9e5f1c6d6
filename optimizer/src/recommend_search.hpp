#pragma once
// Internal: one-dimensional boundary search on a pass/fail function of mu_s (recommend_bounds.cpp),
// and the thread pool's shape the recommender calls. NLopt stays behind this header.

#include <cstddef>
#include <functional>

#include "plinth/runs/parallel.hpp"

namespace plinth::detail {

// A bracket of a sign change: `ok` passes, `fail` fails (either may be the larger).
struct Bracket {
  double ok = 0.0;
  double fail = 0.0;
  int evaluations = 0;
};

// Narrows the bracket to |ok - fail| <= tol. With use_nlopt, NLopt's GN_DIRECT_L searches the
// bracket globally (the failing point nearest `ok` minimises the objective, so a second sign
// change inside the bracket is found, not skipped) for at most max_evaluations, then bisection
// finishes; otherwise bisection alone. Exceptions of `fails` propagate (NLopt's wrapper would
// swallow them; they are carried around it).
Bracket polish_bracket(const std::function<bool(double)>& fails, Bracket start, double tol, bool use_nlopt,
                       int max_evaluations);

// task(i) for i in [0, n) on the one thread pool (plinth/runs/parallel.hpp), `threads` being
// RecommendOptions::threads (0 = hardware concurrency).
inline void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& task) {
  plinth::parallel_for(n, ParallelOptions{threads}, task);
}

}  // namespace plinth::detail

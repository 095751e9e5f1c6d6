#pragma once
// Memory a run will need, estimated before it starts: what grows with the inputs
// (motion samples, copies of them per thread and per sensitivity scene, the rows of a table),
// not the process's fixed cost. The CLI compares an estimate with the memory the process may
// use and refuses the run (exit 2) naming `field`, instead of failing with bad_alloc mid-run.

#include <cstddef>
#include <string>
#include <vector>

#include "plinth/objects/ground_motion.hpp"
#include "plinth/optimizer/recommend.hpp"

namespace plinth {

struct MemoryEstimate {
  double bytes = 0.0;  // estimated peak of the input-dependent allocations
  std::string field;   // the spec field that drives it most, for the message
  std::string change;  // what to change in that field ("fewer levels", ...)
};

// Bytes of one motion's samples: time, horizontal and (when present) vertical channels.
double motion_bytes(const GroundMotion& motion);

// A fragility run (records x levels): the records once, a scaled copy of the largest per
// thread, and per row its CSV text, its slot and its parsed run (limit_states flags).
MemoryEstimate fragility_memory(const std::vector<GroundMotion>& records, std::size_t levels,
                                std::size_t limit_states, unsigned threads);

// A recommendation: the problem's motions, the scene's copy, the sensitivity scenes solved at
// once (up to one per thread, ten in all, each a copy of every motion), and the fragility-style
// curves (curve_points per motion).
MemoryEstimate recommend_memory(const RecommendProblem& problem, const RecommendOptions& options, unsigned threads);

}  // namespace plinth

#include "plinth/optimizer/batch.hpp"

#include "plinth/runs/parallel.hpp"

namespace plinth {

std::vector<SimulationResult> simulate_each(const RigidBody& body, const Surface& surface,
                                            const std::vector<GroundMotion>& motions,
                                            const SimulationOptions& options, const BatchOptions& batch) {
  std::vector<SimulationResult> results(motions.size());
  parallel_for(motions.size(), ParallelOptions{batch.threads},
               [&](std::size_t i) { results[i] = simulate(body, surface, motions[i], options); });
  return results;
}

}  // namespace plinth

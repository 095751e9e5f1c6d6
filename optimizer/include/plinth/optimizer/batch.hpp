#pragma once
// Many independent simulations at once: one scene under each motion of a set, spread over
// threads. Results come back in the order of the motions, whatever the thread count.

#include <vector>

#include "plinth/solver/simulate.hpp"

namespace plinth {

struct BatchOptions {
  int threads = 0;  // 0 = std::thread::hardware_concurrency()
};

std::vector<SimulationResult> simulate_each(const RigidBody& body, const Surface& surface,
                                            const std::vector<GroundMotion>& motions,
                                            const SimulationOptions& options,
                                            const BatchOptions& batch = {});

}  // namespace plinth

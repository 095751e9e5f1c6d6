#include "plinth/optimizer/batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace plinth {

std::vector<SimulationResult> simulate_each(const RigidBody& body, const Surface& surface,
                                            const std::vector<GroundMotion>& motions,
                                            const SimulationOptions& options, const BatchOptions& batch) {
  std::vector<SimulationResult> results(motions.size());
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = std::clamp(batch.threads > 0 ? batch.threads : hw, 1,
                                 static_cast<int>(std::max<std::size_t>(1, motions.size())));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < motions.size(); i = next++) {
      try {
        results[i] = simulate(body, surface, motions[i], options);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::jthread> pool;
    for (int k = 0; k < threads; ++k) pool.emplace_back(worker);
  }
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace plinth

#include "plinth/runs/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace plinth {

int resolve_threads(int requested, std::size_t tasks) {
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int want = requested > 0 ? requested : hw;
  return static_cast<int>(std::clamp<std::size_t>(static_cast<std::size_t>(want), 1, std::max<std::size_t>(1, tasks)));
}

void parallel_for(std::size_t tasks, const ParallelOptions& options, const std::function<void(std::size_t)>& work,
                  const std::function<void(std::size_t)>& done) {
  const int threads = resolve_threads(options.threads, tasks);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex mutex;  // serialises done() and guards failure
  auto worker = [&] {
    while (!stop.load(std::memory_order_relaxed)) {
      const std::size_t i = next.fetch_add(1);
      if (i >= tasks) return;
      try {
        work(i);
        if (done) {
          std::lock_guard lock(mutex);
          if (!stop.load()) done(i);
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
    }
  };
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int k = 0; k < threads; ++k) pool.emplace_back(worker);
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace plinth

// Grid numbering, shards and the deterministic thread pool (plinth/optimizer/sweep.hpp).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "plinth/optimizer/sweep.hpp"

namespace plinth {

std::vector<double> grid_values(double from, double to, int steps, Spacing spacing) {
  if (steps < 1) throw std::invalid_argument("steps must be at least 1, got " + std::to_string(steps));
  if (!std::isfinite(from) || !std::isfinite(to)) throw std::invalid_argument("from and to must be finite");
  if (spacing == Spacing::Log && (from <= 0.0 || to <= 0.0)) {
    throw std::invalid_argument("log spacing needs from > 0 and to > 0");
  }
  std::vector<double> v(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const double f = steps == 1 ? 0.0 : static_cast<double>(i) / (steps - 1);
    v[i] = spacing == Spacing::Log ? std::exp(std::log(from) + f * (std::log(to) - std::log(from)))
                                   : from + f * (to - from);
  }
  v.front() = from;  // exact ends, whatever the rounding of the interpolation
  if (steps > 1) v.back() = to;
  return v;
}

std::size_t grid_size(const std::vector<std::size_t>& axis_sizes) {
  constexpr std::size_t kMax = std::size_t{1} << 53;
  std::size_t n = 1;
  for (std::size_t s : axis_sizes) {
    if (s == 0) throw std::invalid_argument("a grid axis has no values");
    if (n > kMax / s) throw std::invalid_argument("the grid has more than 2^53 points");
    n *= s;
  }
  return n;
}

std::vector<std::size_t> grid_point(std::size_t index, const std::vector<std::size_t>& axis_sizes) {
  std::vector<std::size_t> out(axis_sizes.size());
  for (std::size_t k = axis_sizes.size(); k-- > 0;) {
    out[k] = index % axis_sizes[k];
    index /= axis_sizes[k];
  }
  return out;
}

bool in_shard(std::size_t point, const Shard& shard) {
  return point % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index);
}

void validate(const Shard& shard) {
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw std::invalid_argument("shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                                ": need 0 <= i < N");
  }
}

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

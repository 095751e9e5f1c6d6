#pragma once
// The one thread pool of plinth: every command that spreads independent tasks over threads
// (simulate over motions, recommend, sweep and fragility rows, calibration batches) goes
// through parallel_for, with the project's one meaning of `threads` (0 = hardware concurrency).

#include <cstddef>
#include <functional>

namespace plinth {

struct ParallelOptions {
  int threads = 0;  // 0 = std::thread::hardware_concurrency()
};
// The thread count actually used for `tasks` tasks: at least 1, at most tasks.
int resolve_threads(int requested, std::size_t tasks);

// Calls work(i) for every i in [0, tasks) over a pool of threads; tasks are handed out in
// index order. After work(i) returns, done(i) runs serialised (one at a time, under a lock), in
// completion order: the place to write a row or tick a progress bar. Results are reproducible
// when work(i) depends only on i. The first exception of work or done stops handing out new
// tasks, lets running ones finish and is rethrown. One thread runs on the calling thread.
void parallel_for(std::size_t tasks, const ParallelOptions& options, const std::function<void(std::size_t)>& work,
                  const std::function<void(std::size_t)>& done = {});

}  // namespace plinth

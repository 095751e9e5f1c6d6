#pragma once
// The streamed row engine under `plinth sweep` and `plinth fragility`, without knowing what a
// row is: worker threads compute this rank's tasks (parallel_for), and the calling thread, at
// least every flush interval, hands the finished rows to the ordered row writer: on rank 0
// into the output, on the other ranks into a batch sent to rank 0 over the transport. Rank 0
// also receives the other ranks' rows and writes them as they come. Only the calling thread
// touches the transport (MPI_THREAD_FUNNELED).

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "plinth/runs/progress.hpp"
#include "plinth/runs/transport.hpp"

namespace plinth {

struct RowStream {
  std::vector<std::size_t> task_rows;  // the row id of each of this rank's tasks, increasing
  std::size_t rows_before = 0;         // one past the largest row id already in the output
  int threads = 0;                     // 0 = hardware concurrency
  // How long finished rows may wait before they reach the output (or rank 0): one write and
  // flush per batch instead of per row, which for microsecond simulations was most of the
  // overhead.
  std::chrono::milliseconds flush_interval{100};
  // Computes task t's row into the caller's storage (worker threads, concurrently; each task
  // owns its row), and the row of a computed task, without its newline.
  std::function<void(std::size_t task)> compute;
  std::function<const std::string&(std::size_t task)> row;
  // Rank 0: one row into the output (buffered), and the end of a batch (flush).
  std::function<void(const std::string& row)> write;
  std::function<void()> flush;
  // Rank 0: a row line from another rank, kept by the caller; returns its row id.
  std::function<std::size_t(const std::string& line)> receive;
  ProgressBar* progress = nullptr;  // ticked once per row, computed here or received
};

struct RowStreamSummary {
  std::size_t computed = 0;  // rows computed by this rank
  std::size_t received = 0;  // rows received from the other ranks (rank 0)
  bool in_order = true;      // rank 0: whether the output holds its rows in row order
};

// Runs the stream; the first exception of compute, write, flush, receive or the transport is
// rethrown (after the workers stop).
RowStreamSummary stream_rows(const RowStream& stream, const RankTransport& transport);

}  // namespace plinth

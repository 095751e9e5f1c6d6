#pragma once
// Who computes what: shards (a cluster job array's --shard i/N) and ranks (MPI processes) split
// the units of a run (a sweep's points, or a fragility run's records) round-robin, and each
// process's tasks are the rows of its units that are not yet done.

#include <cstddef>
#include <utility>
#include <vector>

namespace plinth {

// Shard `index` of `count` (0-based): a cluster job array runs shard i with `--shard i/N`.
struct Shard {
  int index = 0;
  int count = 1;
};
// Round-robin over unit indices (unit % count == index), which spreads the expensive corners
// of a grid over all shards instead of giving them to one.
bool in_shard(std::size_t unit, const Shard& shard);
// Throws std::invalid_argument unless 0 <= index < count.
void validate(const Shard& shard);

// The rows of a run: unit u's rows are the tasks (point, k) for k < rows of point; a unit is
// the point, or with split_by_motion the row's motion index k.
struct RowGrid {
  std::vector<std::size_t> row_offset;  // first row of each point; row_offset[points] = rows
  bool split_by_motion = false;

  std::size_t points() const { return row_offset.empty() ? 0 : row_offset.size() - 1; }
  std::size_t rows() const { return row_offset.empty() ? 0 : row_offset.back(); }
  std::size_t rows_of(std::size_t point) const { return row_offset[point + 1] - row_offset[point]; }
  std::size_t row_id(std::size_t point, std::size_t k) const { return row_offset[point] + k; }
  std::size_t unit_of(std::size_t point, std::size_t k) const { return split_by_motion ? k : point; }
};

struct TaskAssignment {
  std::vector<std::pair<std::size_t, std::size_t>> tasks;  // this rank's (point, k), in row order
  std::size_t missing = 0;  // rows of the shard still to compute, over all ranks (for progress)
};
// The rows of `shard` not marked in `done` (by row id), and of those the ones of `rank` of
// `ranks`: every ranks-th unit of the shard, so that ranks and shards nest (shard i/N on R
// ranks is the same split as shards i, i+N, ... of N*R).
TaskAssignment assign_tasks(const RowGrid& grid, const Shard& shard, const std::vector<char>& done, int rank,
                            int ranks);

}  // namespace plinth

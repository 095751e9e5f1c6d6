#include "plinth/runs/shard.hpp"

#include <stdexcept>
#include <string>

namespace plinth {

bool in_shard(std::size_t unit, const Shard& shard) {
  return unit % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index);
}

void validate(const Shard& shard) {
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw std::invalid_argument("shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                                ": need 0 <= i < N");
  }
}

TaskAssignment assign_tasks(const RowGrid& grid, const Shard& shard, const std::vector<char>& done, int rank,
                            int ranks) {
  const auto shard_count = static_cast<std::size_t>(shard.count);
  TaskAssignment out;
  for (std::size_t p = 0; p < grid.points(); ++p) {
    for (std::size_t k = 0; k < grid.rows_of(p); ++k) {
      const std::size_t unit = grid.unit_of(p, k);
      if (!in_shard(unit, shard) || done[grid.row_id(p, k)]) continue;
      ++out.missing;
      if ((unit / shard_count) % static_cast<std::size_t>(ranks) == static_cast<std::size_t>(rank)) {
        out.tasks.emplace_back(p, k);
      }
    }
  }
  return out;
}

}  // namespace plinth

#pragma once
// `plinth sweep`, `plinth merge` and `plinth fragility` (docs/sweep.md): options structs and
// entry points, registered in main.cpp. Each returns the exit code; bad input throws SpecError
// (exit 2), other failures std::exception (exit 1).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/sweep.hpp"
#include "plinth/spec/fragility_json.hpp"
#include "plinth/spec/fragility_spec.hpp"
#include "plinth/spec/spec_options.hpp"
#include "sweep_run.hpp"

namespace plinth::cli {

class MpiContext;  // sweep_mpi.hpp

struct SweepCommand {
  std::filesystem::path spec;
  std::optional<std::filesystem::path> out_csv, out_json, plots;
  bool resume = false;
  bool progress = false;  // progress on stderr even when it is not a terminal
  int threads = 0;
  std::string shard;  // "i/N", "" = whole grid
};
int run_sweep_command(const SweepCommand& cmd);

struct MergeCommand {
  std::vector<std::filesystem::path> inputs;
  std::filesystem::path out;
  std::optional<std::filesystem::path> out_json;
};
int run_merge_command(const MergeCommand& cmd);

struct FragilityCommand {
  std::filesystem::path spec;
  std::optional<std::filesystem::path> out_csv, out_json, plots;
  // Every run (record x level) streamed here as it finishes: --resume continues it, --shard
  // writes only it, and `plinth merge` joins the shards' (docs/sweep.md).
  std::optional<std::filesystem::path> runs_csv;
  bool resume = false;
  bool progress = false;  // progress on stderr even when it is not a terminal
  int threads = 0;
  std::string shard;  // "i/N", "" = every record
};
int run_fragility_command(const FragilityCommand& cmd);

// "i/N" -> Shard (SpecError-free: std::invalid_argument with the fix).
Shard parse_shard(const std::string& text);

// The run options of a streamed table (sweep rows, fragility runs) from the flags they share.
SweepRunOptions table_run_options(int threads, const std::string& shard, const std::optional<std::filesystem::path>& csv,
                                  bool resume, MpiContext& mpi);
// run_rows; under MPI an error ends every rank (the others may be waiting for this one).
SweepTable run_table_on_ranks(const RowJob& job, const SweepRunOptions& options);

// The per-run table: one point per level, one row per record (rows split over shards and MPI
// ranks by record); the analysis is computed from these rows, so that a resumed or merged
// table gives the serial result exactly.
RowJob fragility_job(const FragilitySpec& spec, const std::vector<double>& record_intensity);
FragilityResult fragility_from_table(const FragilitySpec& spec, const std::vector<double>& record_intensity,
                                     const SweepTable& table);
}  // namespace plinth::cli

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
#include "plinth/spec/sweep_run.hpp"
#include "command_line.hpp"
#include "plinth/spec/run_files.hpp"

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

// `plinth sweep`, `plinth merge` and `plinth fragility` and their options, filling cmd when parsed.
inline CLI::App* add_sweep_command(CLI::App& app, SweepCommand& cmd) {
  CLI::App* c = app.add_subcommand("sweep", "Grid over any spec field x the motion set: one CSV row per point x motion");
  add_spec_argument(*c, cmd.spec, "JSON spec with a \"sweep\" section (docs/sweep.md)");
  c->add_option("--out-csv", cmd.out_csv, "CSV of the rows, flushed as they finish (resumable)");
  c->add_option("--out-json", cmd.out_json, "JSON of the rows (stdout when neither output is given)");
  c->add_option("--plots", cmd.plots, "Folder for the spec's SVG maps and plots");
  c->add_flag("--resume", cmd.resume, "Keep the rows already in --out-csv and run only the missing ones");
  add_progress_flag(*c, cmd.progress);
  add_threads_option(*c, cmd.threads, "Threads");
  c->add_option("--shard", cmd.shard, "Run shard i of N (points with index % N == i), e.g. 0/4");
  return c;
}

inline CLI::App* add_merge_command(CLI::App& app, MergeCommand& cmd) {
  CLI::App* c = app.add_subcommand("merge", "Merge the CSVs of sweep (or fragility --runs-csv) shards into the serial CSV");
  c->add_option("inputs", cmd.inputs, "Shard CSVs")->required();
  c->add_option("--out", cmd.out, "Merged CSV")->required();
  c->add_option("--out-json", cmd.out_json, "Also write the merged JSON");
  return c;
}

inline CLI::App* add_fragility_command(CLI::App& app, FragilityCommand& cmd) {
  CLI::App* c = app.add_subcommand("fragility", "Fragility curves: records scaled to intensity levels, lognormal MLE fits");
  add_spec_argument(*c, cmd.spec, "JSON spec with a \"fragility\" section (docs/sweep.md)");
  c->add_option("--out-csv", cmd.out_csv, "CSV: exceedance count and fraction per level and limit state");
  c->add_option("--out-json", cmd.out_json, "JSON result (stdout when absent)");
  c->add_option("--plots", cmd.plots, "Folder for fragility.svg");
  add_threads_option(*c, cmd.threads, "Threads");
  c->add_option("--runs-csv", cmd.runs_csv, "CSV of every record x level run, flushed as they finish (resumable)");
  c->add_flag("--resume", cmd.resume, "Keep the runs already in --runs-csv and simulate only the missing ones");
  add_progress_flag(*c, cmd.progress);
  c->add_option("--shard", cmd.shard, "Run shard i of N (records with index % N == i), e.g. 0/4; needs --runs-csv");
  return c;
}

// A resumable CSV (--out-csv of sweep, --runs-csv of fragility) and its sidecar where it has one:
// the outputs check_outputs() must clear before a run.
void add_resumable_csv(std::vector<OutputFile>& outputs, const std::string& option, const std::filesystem::path& csv);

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

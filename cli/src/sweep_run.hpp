#pragma once
// Running a sweep: one CSV row per grid point x motion, computed over a thread pool (and MPI
// ranks), streamed to the CSV as rows finish, resumable, shardable and mergeable. The final
// CSV and JSON hold the rows sorted by (point, motion_index), so they are byte-identical for any
// thread count, rank count, completion order, resume or shard + merge.
//
// CSV layout (docs/sweep.md):
//   # plinth sweep points=<N> rows=<R> spec=<hash>[ shard=<i>/<n>]
//   point,<axis path>...,motion_index,motion,<output>...
//   0,0.1,...,0,harmonic_9.2hz,...

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/sweep.hpp"
#include "sweep_spec.hpp"

namespace plinth::cli {

class MpiContext;

struct SweepRunOptions {
  int threads = 0;  // per process; 0 = all cores
  Shard shard;
  // Rows are appended here as they finish (written and flushed at least every 0.1 s, so an
  // interruption loses at most the last 0.1 s of work); at the end the file is rewritten
  // sorted. Without a path the rows stay in memory only.
  std::optional<std::filesystem::path> csv;
  bool resume = false;       // keep the rows already in `csv` (same spec and shard) and skip them
  bool progress = true;      // progress bar on stderr (only drawn when it is a terminal)
  const MpiContext* mpi = nullptr;  // null = one process
};

struct SweepTable {
  std::string meta;    // the "# plinth sweep ..." line (no newline)
  std::string header;  // the column names line (no newline)
  std::vector<std::string> rows;  // by global row number (SweepSpec::row_offset); "" = absent
  std::size_t computed = 0;       // rows simulated by this run (the rest came from --resume)
};

// A table of rows keyed by (point, motion_index), the engine under `plinth sweep` and
// `plinth fragility`: rows computed over threads and MPI ranks, streamed to the CSV, resumable,
// shardable and mergeable. Columns: point, <parameter columns>, motion_index, motion, <outputs>.
struct RowJob {
  std::string kind;  // first word of the metadata line: "sweep", "fragility"
  std::string hash;  // of the spec: resume and merge refuse a different one
  std::size_t points = 0;
  std::vector<std::size_t> row_offset;  // first row of each point; row_offset[points] = rows
  std::string header;
  std::size_t parameter_columns = 0;
  // The unit that shards and ranks split: the point (a sweep), or the motion (fragility: one
  // point per level, and the records are the many).
  bool split_by_motion = false;
  // Appends row (point, motion_index) without its newline. Called from several threads.
  std::function<void(std::size_t point, std::size_t motion_index, std::string& out)> row;
};
// "# plinth <kind> points=.. rows=.. spec=..[ shard=i/N]"
std::string table_meta(const std::string& kind, std::size_t points, std::size_t rows, const std::string& hash,
                       const Shard& shard);
// Runs the rows of the shard that are not yet in the CSV (all of them on MPI rank 0, which
// receives the other ranks' rows as they finish). Throws std::runtime_error when a resumed CSV
// belongs to another spec or shard or is damaged.
SweepTable run_rows(const RowJob& job, const SweepRunOptions& options);
// The rows --resume keeps from the text of an existing CSV of `job` (by global row number, ""
// = absent): blank lines and CRLF accepted, a last line cut short dropped; SpecError naming the
// line for another spec or shard, a row of the wrong width, index or shard, a cell plinth
// cannot have written, or two different rows for one (point, motion).
std::vector<std::string> resumed_rows(const std::string& text, const std::string& origin, const RowJob& job,
                                      const Shard& shard);

std::string sweep_header(const SweepSpec& sweep);
RowJob sweep_job(const SweepSpec& sweep);

// run_rows over the sweep's grid points x motions.
SweepTable run_sweep(const SweepSpec& sweep, const SweepRunOptions& options);

// Meta, header and the present rows in order, each line ending in '\n'.
std::string sweep_csv(const SweepTable& table);
// The JSON form of a sweep CSV: {"sweep": {...}, "rows": [...]} ("fragility" for those), typed from the CSV cells so
// that a merged CSV gives the same JSON as a serial run.
nlohmann::ordered_json sweep_json(const std::string& csv_text);
// Merges shard CSVs (name, text) of a sweep or a fragility run into the serial CSV. Throws std::runtime_error naming the file
// when metadata or headers differ, a row is duplicated, or rows are missing (SpecError: exit 2).
std::string merge_sweep_csv(const std::vector<std::pair<std::string, std::string>>& files);

// The CSV text of a grid value (numbers as the shortest text that reads back exactly).
std::string value_cell(const nlohmann::json& value);
// The CSV text of one output of a result: the value summary_json(result, points) gives at that
// dotted key (null -> empty), without building the whole summary for the common keys.
std::string output_cell(const std::string& key, const SimulationResult& result, const std::vector<BodyPoint>& points);
// The shortest text that reads back to the same double ("" for NaN and infinities).
std::string number_cell(double x);

// RFC 4180 fields of one line (quotes, doubled quotes).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace plinth::cli

#pragma once
// Running a sweep: one CSV row per grid point x motion, computed over a thread pool (and MPI
// ranks), streamed to the CSV as rows finish, resumable, shardable and mergeable. The final
// CSV and JSON hold the rows sorted by (point, motion_index), so they are byte-identical for any
// thread count, rank count, completion order, resume or shard + merge.
//
// On disk (docs/sweep.md) a table is two files: the CSV, header first so that pandas and
// spreadsheets open it as it is,
//   point,<axis path>...,motion_index,motion,<output>...
//   0,0.1,...,0,harmonic_9.2hz,...
// and its metadata beside it in "<csv>.meta.json" (kind, points, rows, spec hash, shard, and the
// plinth version, commit and date that wrote it). In memory, and in the readers below, a table
// is its "table text": the identity line
//   # plinth sweep points=<N> rows=<R> spec=<hash>[ shard=<i>/<n>]
// followed by the CSV, which is also the one-file layout of earlier plinth versions, still read
// on --resume and merge (read_table_text).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/sweep.hpp"
#include "plinth/runs/transport.hpp"
#include "plinth/spec/sweep_spec.hpp"

namespace plinth::cli {

struct SweepRunOptions {
  int threads = 0;  // per process; 0 = all cores
  Shard shard;
  // Rows are appended here as they finish (written and flushed at least every 0.1 s, so an
  // interruption loses at most the last 0.1 s of work); at the end the file is rewritten
  // sorted. Without a path the rows stay in memory only.
  std::optional<std::filesystem::path> csv;
  bool resume = false;       // keep the rows already in `csv` (same spec and shard) and skip them
  bool progress = true;      // progress bar on stderr (only drawn when it is a terminal)
  bool progress_always = false;  // --progress: drawn even when stderr is not a terminal
  const RankTransport* transport = nullptr;  // the ranks (sweep_mpi.hpp); null = one process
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
// The identity line "# plinth <kind> points=.. rows=.. spec=..[ shard=i/N]".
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
// line_shift: 1 when the identity line came from the sidecar, so that messages give the CSV
// file's own line numbers.
std::vector<std::string> resumed_rows(const std::string& text, const std::string& origin, const RowJob& job,
                                      const Shard& shard, std::size_t line_shift = 0);

std::string sweep_header(const SweepSpec& sweep);
RowJob sweep_job(const SweepSpec& sweep);

// run_rows over the sweep's grid points x motions.
SweepTable run_sweep(const SweepSpec& sweep, const SweepRunOptions& options);

// The table text: identity line, header and the present rows in order, each line ending in '\n'.
std::string sweep_csv(const SweepTable& table);

// "<csv>.meta.json", the sidecar that holds a table CSV's metadata.
std::filesystem::path meta_path(const std::filesystem::path& csv);
// Whether a table written to `csv` gets a sidecar: not when csv is a device or FIFO (the rows
// are streamed through, nothing there can be resumed, and /dev/null.meta.json must not appear).
bool writes_sidecar(const std::filesystem::path& csv);
// The files of a table text on disk: the sidecar (identity as JSON, with the provenance), then
// the header-first CSV. The sidecar comes first so that an all-or-none write that is cut
// between its renames never leaves a CSV without its metadata.
std::vector<std::pair<std::filesystem::path, std::string>> table_files(const std::filesystem::path& csv,
                                                                       const std::string& table_text);
// The CSV part of a table text (everything after the identity line).
std::string csv_part(const std::string& table_text);
// The identity line of a sidecar's text; SpecError naming `origin` when it is not one plinth
// wrote (not JSON, a key missing or of the wrong type, a hash or shard that is not plain text).
std::string identity_from_meta_json(const std::string& text, const std::string& origin);
// The table text of a CSV on disk: the CSV with its sidecar's identity line in front, or, for
// the earlier one-file layout (first line "# plinth ..."), the file as it is. SpecError when the
// CSV has neither. *line_shift (when given) becomes 1 when the identity line came from the
// sidecar, 0 when from the file.
std::string read_table_text(const std::filesystem::path& csv, std::size_t* line_shift = nullptr);
// The JSON form of a sweep CSV: {"sweep": {...}, "rows": [...]} ("fragility" for those), typed from the CSV cells so
// that a merged CSV gives the same JSON as a serial run.
nlohmann::ordered_json sweep_json(const std::string& csv_text);
// Merges shard CSVs (name, text) of a sweep or a fragility run into the serial CSV. Throws std::runtime_error naming the file
// when metadata or headers differ, a row is duplicated, or rows are missing (SpecError: exit 2).
// line_shifts[f]: as resumed_rows' line_shift, for file f (0 when absent).
std::string merge_sweep_csv(const std::vector<std::pair<std::string, std::string>>& files,
                            const std::vector<std::size_t>& line_shifts = {});

// The CSV text of one output of a result: the value summary_json(result, points) gives at that
// dotted key (null -> empty), without building the whole summary for the common keys.
std::string output_cell(const std::string& key, const SimulationResult& result, const std::vector<BodyPoint>& points);

// RFC 4180 fields of one line (quotes, doubled quotes).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace plinth::cli

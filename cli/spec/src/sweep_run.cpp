#include "plinth/spec/sweep_run.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "plinth/spec/result_json.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/spec/provenance.hpp"
#include "plinth/spec/run_files.hpp"
#include "plinth/objects/intensity.hpp"
#include "plinth/objects/motion_pair.hpp"
#include "plinth/runs/row_stream.hpp"
#include "plinth/runs/shard.hpp"
#include "plinth/spec/sweep_units.hpp"

namespace plinth::cli {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// A CSV cell back to a typed JSON value: empty -> null, true/false, integers, doubles (the
// 17-digit text round-trips), anything else a string.
ordered_json typed(const std::string& s) {
  if (s.empty()) return nullptr;
  if (s == "true") return true;
  if (s == "false") return false;
  const bool integer = s.find_first_of(".eEnN") == std::string::npos;
  if (integer) {
    long long v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc() && p == s.data() + s.size()) return v;
  }
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  if (end == s.c_str() + s.size() && errno == 0 && std::isfinite(d)) return d;
  return s;
}

struct Meta {
  std::string kind;  // "sweep", "fragility"
  std::size_t points = 0, rows = 0;
  std::string spec;
  std::string shard;  // "" when not a shard
};

Meta parse_meta(const std::string& line, const std::string& origin) {
  const std::string prefix = "# plinth ";
  const auto bad = [&] {
    return SpecError("", origin + ": not a plinth sweep or fragility CSV (first line must start with \"# plinth sweep \" or \"# plinth fragility \")");
  };
  if (!line.starts_with(prefix)) throw bad();
  Meta m;
  std::istringstream in(line.substr(prefix.size()));
  if (!(in >> m.kind) || (m.kind != "sweep" && m.kind != "fragility")) throw bad();
  std::string item;
  while (in >> item) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw SpecError("", origin + ": malformed metadata \"" + item + "\"");
    const std::string k = item.substr(0, eq), v = item.substr(eq + 1);
    const auto count = [&] {
      std::size_t n = 0;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
      if (ec != std::errc() || end != v.data() + v.size()) {
        throw SpecError("", origin + ": malformed metadata \"" + item + "\" (expected a whole number)");
      }
      return n;
    };
    if (k == "points") m.points = count();
    else if (k == "rows") m.rows = count();
    else if (k == "spec") m.spec = v;
    else if (k == "shard") m.shard = v;
  }
  return m;
}

// The lines of a CSV text, without their line endings (LF or CRLF: a file that passed through
// a Windows editor is still the same table).
std::vector<std::string> lines_of(const std::string& text, bool* last_complete = nullptr) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t nl = text.find('\n', i);
    if (nl == std::string::npos) {
      out.push_back(text.substr(i));
      if (last_complete) *last_complete = false;
      return out;
    }
    out.push_back(text.substr(i, nl - i));
    if (!out.back().empty() && out.back().back() == '\r') out.back().pop_back();
    i = nl + 1;
  }
  if (last_complete) *last_complete = true;
  return out;
}

std::string slurp(const std::filesystem::path& p) { return read_input_file(p); }

std::size_t index_cell(const std::string& s) {
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
    throw std::invalid_argument("\"" + s + "\" is not a row index");
  }
  return n;
}

// The (point, motion_index) key of a data line, for a header with `axes` parameter columns.
std::pair<std::size_t, std::size_t> row_key(const std::vector<std::string>& fields, std::size_t axes) {
  if (fields.size() < axes + 3) throw std::invalid_argument("too few columns");
  return {index_cell(fields[0]), index_cell(fields[axes + 1])};
}

// Why an output cell of a resumed row cannot have been written by plinth ("" when it can):
// cells are empty (null), true/false, finite numbers in full, or the names of modes,
// terminations, corners and rocking models; "message" is free text.
std::string bad_output_cell(const std::string& column, const std::string& cell) {
  if (cell.empty() || cell == "true" || cell == "false" || column == "message") return "";
  double x = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
  if (ec == std::errc() && end == cell.data() + cell.size()) {
    return std::isfinite(x) ? "" : "\"" + cell + "\" is not finite (plinth writes an empty cell)";
  }
  static const std::set<std::string> words = [] {
    std::set<std::string> w;
    const auto add = [&w](const auto& table) {
      for (const auto& row : table) w.insert(row.name);
    };
    add(kCornerNames);
    add(kRockingModelNames);
    add(kFootprintAxisNames);
    add(kModeNames);
    add(kTerminationNames);
    return w;
  }();
  return words.count(cell) ? "" : "\"" + cell + "\" is not a number or a value plinth writes";
}

// A header line as plinth writes it now: a CSV from before units were added to the output
// columns (max_abs_slide, not max_abs_slide_m) reads as the same table.
std::string current_header(const std::string& line) {
  std::string out;
  for (const std::string& name : with_unit_columns(split_csv_line(line))) {
    if (!out.empty()) out += ',';
    out += csv_field(name);
  }
  return out;
}

std::size_t axis_columns(const std::vector<std::string>& header, const std::string& origin) {
  const auto it = std::find(header.begin(), header.end(), "motion_index");
  if (header.empty() || header[0] != "point" || it == header.end() || it + 1 == header.end() || it[1] != "motion") {
    throw SpecError("", origin + ": the header must start with \"point\" and contain \"motion_index,motion\"");
  }
  return static_cast<std::size_t>(it - header.begin()) - 1;
}


// The summary keys written straight from the result (a sweep of microsecond simulations
// would otherwise spend its time building summaries); the others go through summary_json.
// Tests check every one against summary_json.
using CellWriter = void (*)(const SimulationResult&, std::string&);
CellWriter fast_writer(const std::string& key) {
  static const std::map<std::string, CellWriter> writers{
      {"max_theta_over_alpha", [](const SimulationResult& r, std::string& o) { append_number(o, r.max_theta_over_alpha); }},
      {"max_abs_theta", [](const SimulationResult& r, std::string& o) { append_number(o, r.max_abs_theta); }},
      {"overturned", [](const SimulationResult& r, std::string& o) { o += r.overturned ? "true" : "false"; }},
      {"overturn_time", [](const SimulationResult& r, std::string& o) { if (r.overturned) append_number(o, r.overturn_time_s); }},
      {"max_abs_slide", [](const SimulationResult& r, std::string& o) { append_number(o, r.max_abs_slide); }},
      {"max_slide_right", [](const SimulationResult& r, std::string& o) { append_number(o, r.max_slide_right); }},
      {"max_slide_left", [](const SimulationResult& r, std::string& o) { append_number(o, r.max_slide_left); }},
      {"residual_slide", [](const SimulationResult& r, std::string& o) { append_number(o, r.residual_slide); }},
      {"slide_path", [](const SimulationResult& r, std::string& o) { append_number(o, r.slide_path); }},
      {"impacts", [](const SimulationResult& r, std::string& o) { o += std::to_string(r.impacts); }},
      {"first_mode", [](const SimulationResult& r, std::string& o) { o += to_string(r.first_mode); }},
      {"first_slip_time", [](const SimulationResult& r, std::string& o) { append_number(o, r.first_slip_time_s); }},
      {"first_uplift_time", [](const SimulationResult& r, std::string& o) { append_number(o, r.first_uplift_time_s); }},
      {"peak_abs_acceleration", [](const SimulationResult& r, std::string& o) { append_number(o, r.peak_abs_acceleration_mps2); }},
      {"termination", [](const SimulationResult& r, std::string& o) { o += to_string(r.termination); }},
      {"end_time", [](const SimulationResult& r, std::string& o) { append_number(o, r.end_time_s); }},
      {"time_in_mode.rest", [](const SimulationResult& r, std::string& o) { append_number(o, r.time_in_mode.rest); }},
      {"time_in_mode.slide", [](const SimulationResult& r, std::string& o) { append_number(o, r.time_in_mode.slide); }},
      {"time_in_mode.rock", [](const SimulationResult& r, std::string& o) { append_number(o, r.time_in_mode.rock); }},
      {"time_in_mode.slide_rock", [](const SimulationResult& r, std::string& o) { append_number(o, r.time_in_mode.slide_rock); }},
      {"time_in_mode.flight", [](const SimulationResult& r, std::string& o) { append_number(o, r.time_in_mode.flight); }},
  };
  const auto it = writers.find(key);
  return it == writers.end() ? nullptr : it->second;
}

// ",<value>" of one motion.* output of a motion with measures `im`; pga_g in the run's g.
std::string motion_cell(const IntensityMeasures& im, const std::string& key, double gravity_mps2) {
  std::string cell = ",";
  if (key == "motion.pga") append_number(cell, im.pga_mps2);
  else if (key == "motion.pga_g") append_number(cell, im.pga_mps2 / gravity_mps2);
  else if (key == "motion.pgv") append_number(cell, im.pgv_mps);
  else if (key == "motion.duration") append_number(cell, im.duration_s);
  return cell;
}

// The row builder of a sweep: output keys resolved once, the shared motions' names and
// measures formatted once, so that a row costs a simulation plus a few number conversions.
class SweepRows {
 public:
  explicit SweepRows(const SweepSpec& sweep) : sweep_(sweep) {
    for (const std::string& key : sweep.outputs) {
      Column c;
      c.key = key;
      c.motion = key.starts_with("motion.");
      c.fast = c.motion ? nullptr : fast_writer(key);
      columns_.push_back(std::move(c));
    }
    if (!sweep.motions_vary) {
      // Gravity is then the same at every point (a gravity axis makes the motions vary).
      const double g = sweep.point_specs.empty() ? kStandardGravity : sweep.point_specs.front().options.gravity_mps2;
      for (const GroundMotion& m : sweep.motions) shared_.push_back(prepare(m, g));
    }
  }

  void operator()(std::size_t point, std::size_t motion_index, std::string& row) const {
    const SimulateSpec& ps = sweep_.point_specs[point];
    std::vector<GroundMotion> own;
    if (sweep_.motions_vary) own = parse_simulate_spec(point_json(sweep_, point), sweep_.base_dir).motions;
    const GroundMotion& motion = sweep_.motions_vary ? own.at(motion_index) : sweep_.motions.at(motion_index);
    // Oriented sweeps: the worst orientation and axis of the pair governs the row.
    std::optional<OrientedResult> oriented;
    if (sweep_.oriented) {
      oriented = simulate_oriented(ps.body, ps.depth_body ? *ps.depth_body : ps.body, ps.surface, motion, ps.options,
                                   ps.placement);
    }
    const SimulationResult r = oriented ? oriented->governing() : simulate(ps.body, ps.surface, motion, ps.options);
    const Prepared prepared = sweep_.motions_vary ? prepare(motion, ps.options.gravity_mps2) : Prepared{};
    const Prepared& m = sweep_.motions_vary ? prepared : shared_.at(motion_index);

    row += std::to_string(point);
    std::size_t index = point;  // mixed radix, last axis fastest (grid_point without allocating)
    const std::size_t A = sweep_.axes.size();
    std::size_t on_stack[16];
    std::vector<std::size_t> many(A > 16 ? A : 0);
    std::size_t* idx = A > 16 ? many.data() : on_stack;
    for (std::size_t k = A; k-- > 0;) {
      idx[k] = index % sweep_.axes[k].values.size();
      index /= sweep_.axes[k].values.size();
    }
    for (std::size_t k = 0; k < A; ++k) {
      row += ',';
      row += sweep_.axes[k].cells[idx[k]];
    }
    row += ',';
    row += std::to_string(motion_index);
    row += ',';
    row += m.name;
    std::size_t next_motion_cell = 0;
    for (const Column& c : columns_) {
      if (c.motion) {
        row += m.cells[next_motion_cell++];
        continue;
      }
      row += ',';
      if (c.key == "orientation_deg") append_number(row, oriented->orientation_deg);
      else if (c.key == "axis") row += to_string(oriented->axis);
      else if (c.fast) c.fast(r, row);
      else row += output_cell(c.key, r, ps.options.points);
    }
  }

 private:
  struct Column {
    std::string key;
    bool motion = false;
    CellWriter fast = nullptr;
  };
  struct Prepared {
    std::string name;                // CSV field of the motion's name
    std::vector<std::string> cells;  // ",<value>" of each motion.* output, in order
  };
  Prepared prepare(const GroundMotion& m, double gravity_mps2) const {
    Prepared p;
    p.name = csv_field(m.name);
    std::optional<IntensityMeasures> im;  // once per motion, and only when a column needs it
    for (const Column& c : columns_) {
      if (!c.motion) continue;
      if (!im) {
        im = intensity_measures(m);
        if (m.is_pair()) {  // a pair's: the peaks over every direction
          im->pga_mps2 = rotd100_pga(m);
          im->pgv_mps = rotd100_pgv(m);
        }
      }
      p.cells.push_back(motion_cell(*im, c.key, gravity_mps2));
    }
    return p;
  }

  const SweepSpec& sweep_;
  std::vector<Column> columns_;
  std::vector<Prepared> shared_;
};

}  // namespace

std::string output_cell(const std::string& key, const SimulationResult& r, const std::vector<BodyPoint>& points) {
  if (const CellWriter fast = fast_writer(key)) {
    std::string out;
    fast(r, out);
    return out;
  }
  const ordered_json summary = summary_json(r, points);
  const ordered_json* v = find_key(summary, key);
  return v ? value_cell(*v) : std::string();
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(std::move(cur));
  return out;
}

std::string table_meta(const std::string& kind, std::size_t points, std::size_t rows, const std::string& hash,
                       const Shard& shard) {
  std::string m = "# plinth " + kind + " points=" + std::to_string(points) + " rows=" + std::to_string(rows) +
                  " spec=" + hash;
  if (shard.count > 1) m += " shard=" + std::to_string(shard.index) + "/" + std::to_string(shard.count);
  return m;
}

std::string sweep_header(const SweepSpec& sweep) {
  std::string h = "point";
  for (const auto& a : sweep.axes) {
    h += ',';
    h += csv_field(a.path);
  }
  h += ",motion_index,motion";
  for (const auto& o : sweep.outputs) {
    h += ',';
    h += csv_field(output_column(o));
  }
  return h;
}

RowJob sweep_job(const SweepSpec& sweep) {
  RowJob job;
  job.kind = "sweep";
  job.hash = sweep.hash;
  job.points = sweep.points;
  job.row_offset = sweep.row_offset;
  job.header = sweep_header(sweep);
  job.parameter_columns = sweep.axes.size();
  job.row = [rows = std::make_shared<SweepRows>(sweep)](std::size_t p, std::size_t k, std::string& out) { (*rows)(p, k, out); };
  return job;
}

SweepTable run_sweep(const SweepSpec& sweep, const SweepRunOptions& options) { return run_rows(sweep_job(sweep), options); }


std::vector<std::string> resumed_rows(const std::string& text, const std::string& origin, const RowJob& job,
                                      const Shard& shard, std::size_t line_shift) {
  const std::size_t total_rows = job.row_offset.at(job.points);
  const std::size_t columns = split_csv_line(job.header).size();
  const std::string meta = table_meta(job.kind, job.points, total_rows, job.hash, shard);
  auto row_id = [&](std::size_t p, std::size_t k) { return job.row_offset[p] + k; };
  auto rows_of = [&](std::size_t p) { return job.row_offset[p + 1] - job.row_offset[p]; };
  auto in_this_shard = [&](std::size_t p, std::size_t k) {
    return p < job.points && in_shard(job.split_by_motion ? k : p, shard);
  };
  std::vector<std::string> rows(total_rows);
  bool complete = true;
  std::vector<std::string> lines = lines_of(text, &complete);
  // Blank lines (an editor's trailing newline) carry nothing: drop them, keeping the line
  // numbers of the others for the messages.
  std::vector<std::size_t> line_no;
  {
    std::vector<std::string> kept_lines;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (lines[i].empty()) {
        if (i + 1 == lines.size()) complete = true;  // a cut-short empty line is no line
        continue;
      }
      kept_lines.push_back(std::move(lines[i]));
      line_no.push_back(i + 1);
    }
    lines.swap(kept_lines);
  }
  if (lines.size() >= 1 && (lines.size() > 1 || complete)) {
    if (lines[0] != meta) {
      throw SpecError("", origin + ": cannot resume: it was written for another spec or shard (\"" + lines[0] +
                              "\", this run is \"" + meta + "\")");
    }
    // An old header (outputs without units) is accepted; the resumed file gets the new one.
    if (lines.size() >= 2 && (lines.size() > 2 || complete) && current_header(lines[1]) != job.header) {
      throw SpecError("", origin + ": cannot resume: its header differs from this spec's");
    }
  }
  const std::vector<std::string> header_fields = split_csv_line(job.header);
  std::vector<std::size_t> row_line(total_rows, 0);  // the line each kept row came from
  for (std::size_t i = 2; i < lines.size(); ++i) {
    // An interrupted write leaves at most the last line cut short: drop it.
    if (i + 1 == lines.size() && !complete) break;
    const std::string where = origin + ": line " + std::to_string(line_no[i] - line_shift) + ": ";
    const auto fields = split_csv_line(lines[i]);
    if (fields.size() != columns) {
      throw SpecError("", where + "has " + std::to_string(fields.size()) + " fields, the header " +
                              std::to_string(columns) + "; it is not a row of this " + job.kind);
    }
    std::size_t p = 0, k = 0;
    try {
      std::tie(p, k) = row_key(fields, job.parameter_columns);
    } catch (const std::exception& e) {
      throw SpecError("", where + e.what() + "; it is not a row of this " + job.kind);
    }
    if (!(p < job.points && k < rows_of(p) && in_this_shard(p, k))) {
      throw SpecError("", where + "point " + std::to_string(p) + " motion " + std::to_string(k) +
                              " is not a row of this " + job.kind + (shard.count > 1 ? " shard" : ""));
    }
    for (std::size_t c = job.parameter_columns + 3; c < columns; ++c) {
      if (const std::string why = bad_output_cell(header_fields[c], fields[c]); !why.empty()) {
        throw SpecError("", where + header_fields[c] + ": " + why + "; remove the line to recompute the row");
      }
    }
    std::string& slot = rows[row_id(p, k)];
    if (!slot.empty() && slot != lines[i]) {
      throw SpecError("", where + "point " + std::to_string(p) + " motion " + std::to_string(k) +
                              " differs from line " + std::to_string(row_line[row_id(p, k)] - line_shift) +
                              "; remove the wrong one (or both, to recompute it)");
    }
    slot = lines[i];
    row_line[row_id(p, k)] = line_no[i];
  }
  return rows;
}

namespace {

// The rows a resumed run keeps (by global row number, "" = absent): those of the CSV that
// belong to this spec and shard, read on rank 0 (none without --resume or a CSV yet).
std::vector<std::string> resumed_from_csv(const RowJob& job, const SweepRunOptions& options) {
  std::vector<std::string> rows(job.row_offset.at(job.points));
  if (options.resume && options.csv && std::filesystem::exists(*options.csv)) {
    std::size_t shift = 0;
    const std::string text = read_table_text(*options.csv, &shift);
    rows = resumed_rows(text, options.csv->string(), job, options.shard, shift);
  }
  return rows;
}

// The CSV as rank 0 streams it: rewritten at the start with exactly the kept rows, then
// appended to (buffered, flushed once per batch).
class CsvAppender {
 public:
  CsvAppender(const std::filesystem::path& csv, const SweepTable& kept) : csv_(csv) {
    write_files_atomically(table_files(csv, sweep_csv(kept)));
    out_ = std::fopen(csv.c_str(), "ab");
    if (!out_) throw std::runtime_error(csv.string() + ": cannot open for appending");
    std::setvbuf(out_, nullptr, _IOFBF, std::size_t{1} << 16);
  }
  ~CsvAppender() {
    if (out_) std::fclose(out_);
  }
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;

  void write(const std::string& row) {
    if (std::fwrite(row.data(), 1, row.size(), out_) != row.size() || std::fputc('\n', out_) == EOF) fail();
  }
  void flush() {
    if (std::fflush(out_) != 0) fail();
  }
  void close() {
    std::fclose(out_);
    out_ = nullptr;
  }

 private:
  [[noreturn]] void fail() const { throw std::runtime_error(csv_.string() + ": write failed"); }
  std::filesystem::path csv_;
  std::FILE* out_ = nullptr;
};

}  // namespace

SweepTable run_rows(const RowJob& job, const SweepRunOptions& options) {
  validate(options.shard);
  if (options.resume && !options.csv) throw std::invalid_argument(std::string("--resume needs the CSV to resume: ") + (job.kind == "sweep" ? "--out-csv" : "--runs-csv") + " FILE");
  const LocalTransport one_process;
  const RankTransport& transport = options.transport ? *options.transport : one_process;
  const int rank = transport.rank();
  const RowGrid grid{job.row_offset, job.split_by_motion};
  const std::size_t total_rows = job.row_offset.at(job.points);

  SweepTable table;
  table.meta = table_meta(job.kind, job.points, total_rows, job.hash, options.shard);
  table.header = job.header;
  table.rows.assign(total_rows, std::string());

  // Rank 0 owns the CSV: read what a resumed run keeps, then rewrite it with exactly those
  // rows; every rank learns which rows are kept.
  std::optional<CsvAppender> csv;
  std::string kept_text;
  if (rank == 0 && options.csv) {
    table.rows = resumed_from_csv(job, options);
    for (std::size_t id = 0; id < total_rows; ++id) {
      if (!table.rows[id].empty()) kept_text += std::to_string(id) + "\n";
    }
    csv.emplace(*options.csv, table);
  }
  kept_text = transport.broadcast(kept_text);
  std::vector<char> kept(total_rows, 0);
  {
    std::istringstream in(kept_text);
    for (std::size_t id; in >> id;) kept[id] = 1;
  }

  // This process's tasks: missing rows of its shard and of its rank.
  const TaskAssignment assigned = assign_tasks(grid, options.shard, kept, rank, transport.size());
  const auto& tasks = assigned.tasks;
  ProgressBar bar(rank == 0 ? assigned.missing : 0, job.kind,
                  options.progress && rank == 0 && (options.progress_always || isatty(STDERR_FILENO)));
  RowStream stream;
  stream.threads = options.threads;
  for (const auto& [p, k] : tasks) stream.task_rows.push_back(grid.row_id(p, k));
  for (std::size_t id = 0; id < total_rows; ++id) {
    if (kept[id]) stream.rows_before = id + 1;
  }
  stream.compute = [&](std::size_t t) {
    const auto [p, k] = tasks[t];
    std::string& row = table.rows[grid.row_id(p, k)];  // each task owns its slot
    row.reserve(160);
    job.row(p, k, row);
  };
  stream.row = [&](std::size_t t) -> const std::string& { return table.rows[stream.task_rows[t]]; };
  stream.write = [&](const std::string& row) {
    if (csv) csv->write(row);
  };
  stream.flush = [&] {
    if (csv) csv->flush();
  };
  stream.receive = [&](const std::string& line) {
    const auto [p, k] = row_key(split_csv_line(line), job.parameter_columns);
    table.rows[grid.row_id(p, k)] = line;
    return grid.row_id(p, k);
  };
  stream.progress = &bar;
  const RowStreamSummary summary = stream_rows(stream, transport);
  bar.finish();
  table.computed = summary.computed + summary.received;

  if (csv) {
    csv->close();
    // Rows written out of order (threads, ranks, resume): the file is rewritten sorted.
    if (!summary.in_order) write_files_atomically({{*options.csv, csv_part(sweep_csv(table))}});
  }
  return table;
}

std::string sweep_csv(const SweepTable& table) {
  std::string s = table.meta + "\n" + table.header + "\n";
  for (const auto& r : table.rows) {
    if (!r.empty()) s += r + "\n";
  }
  return s;
}

std::filesystem::path meta_path(const std::filesystem::path& csv) {
  std::filesystem::path m = csv;
  m += ".meta.json";
  return m;
}

bool writes_sidecar(const std::filesystem::path& csv) {
  std::error_code ec;
  const auto st = std::filesystem::status(csv, ec);
  return !std::filesystem::exists(st) || std::filesystem::is_regular_file(st);
}

std::string csv_part(const std::string& table_text) {
  const std::size_t nl = table_text.find('\n');
  return nl == std::string::npos ? std::string() : table_text.substr(nl + 1);
}

std::vector<std::pair<std::filesystem::path, std::string>> table_files(const std::filesystem::path& csv,
                                                                       const std::string& table_text) {
  const std::size_t nl = table_text.find('\n');
  const Meta m = parse_meta(table_text.substr(0, nl), csv.string());
  ordered_json j;
  j["kind"] = m.kind;
  j["points"] = m.points;
  j["rows"] = m.rows;
  j["spec_hash"] = m.spec;
  if (!m.shard.empty()) j["shard"] = m.shard;
  // Provenance lives here rather than in the CSV, so that the CSVs of two runs (threads, ranks,
  // shards + merge, resume) still compare byte for byte; its date follows SOURCE_DATE_EPOCH.
  j = with_provenance(std::move(j));
  if (!writes_sidecar(csv)) return {{csv, csv_part(table_text)}};
  return {{meta_path(csv), j.dump(2) + "\n"}, {csv, csv_part(table_text)}};
}

std::string identity_from_meta_json(const std::string& text, const std::string& origin) {
  const auto bad = [&](const std::string& why) {
    return SpecError("", origin + ": not the metadata of a plinth sweep or fragility CSV (" + why + ")");
  };
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw bad("not a JSON object");
  const auto plain = [](const std::string& v, const std::string& extra) {
    return !v.empty() && v.size() <= 64 &&
           std::all_of(v.begin(), v.end(), [&](char c) { return std::isalnum(static_cast<unsigned char>(c)) || extra.find(c) != std::string::npos; });
  };
  const auto text_of = [&](const char* key, const std::string& extra, bool required) -> std::string {
    if (!j.contains(key)) {
      if (required) throw bad(std::string("\"") + key + "\" is missing");
      return "";
    }
    if (!j.at(key).is_string() || !plain(j.at(key).get<std::string>(), extra)) {
      throw bad(std::string("\"") + key + "\" must be plain text");
    }
    return j.at(key).get<std::string>();
  };
  const auto count_of = [&](const char* key) -> std::size_t {
    if (!j.contains(key) || !j.at(key).is_number_unsigned()) throw bad(std::string("\"") + key + "\" must be a whole number");
    return j.at(key).get<std::size_t>();
  };
  const std::string kind = text_of("kind", "", true);
  if (kind != "sweep" && kind != "fragility") throw bad("\"kind\" must be \"sweep\" or \"fragility\"");
  const std::size_t points = count_of("points"), rows = count_of("rows");
  const std::string hash = text_of("spec_hash", "", true), shard = text_of("shard", "/", false);
  std::string line = "# plinth " + kind + " points=" + std::to_string(points) + " rows=" + std::to_string(rows) +
                     " spec=" + hash;
  if (!shard.empty()) line += " shard=" + shard;
  return line;
}

std::string read_table_text(const std::filesystem::path& csv, std::size_t* line_shift) {
  const std::string text = slurp(csv);
  if (line_shift) *line_shift = 0;
  if (text.starts_with("# plinth ")) return text;  // the one-file layout of earlier versions
  const std::filesystem::path m = meta_path(csv);
  std::error_code ec;
  if (!std::filesystem::exists(m, ec)) {
    throw SpecError("", csv.string() + ": its metadata file " + m.string() +
                            " is missing (it records the spec and shard the rows belong to); keep the two together");
  }
  if (line_shift) *line_shift = 1;
  return identity_from_meta_json(slurp(m), m.string()) + "\n" + text;
}

ordered_json sweep_json(const std::string& csv_text) {
  const auto lines = lines_of(csv_text);
  if (lines.size() < 2) throw std::runtime_error("sweep CSV: missing metadata or header line");
  const Meta meta = parse_meta(lines[0], "sweep CSV");
  const auto header = split_csv_line(lines[1]);
  const std::size_t axes = axis_columns(header, "sweep CSV");
  ordered_json info;
  info["points"] = meta.points;
  info["rows"] = meta.rows;
  info["spec_hash"] = meta.spec;
  if (!meta.shard.empty()) info["shard"] = meta.shard;
  info["parameters"] = std::vector<std::string>(header.begin() + 1, header.begin() + 1 + static_cast<long>(axes));
  // The JSON names outputs by their summary keys (max_abs_slide), as sweep.outputs does.
  std::vector<std::string> keys;
  for (auto it = header.begin() + 3 + static_cast<long>(axes); it != header.end(); ++it) keys.push_back(output_key(*it));
  info["outputs"] = keys;
  ordered_json rows = ordered_json::array();
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const auto f = split_csv_line(lines[i]);
    if (f.size() != header.size()) throw SpecError("", "sweep CSV: line " + std::to_string(i + 1) + " has " + std::to_string(f.size()) + " fields, the header " + std::to_string(header.size()));
    ordered_json row;
    row["point"] = typed(f[0]);
    ordered_json params = ordered_json::object();
    for (std::size_t a = 0; a < axes; ++a) params[header[1 + a]] = typed(f[1 + a]);
    row["parameters"] = params;
    row["motion_index"] = typed(f[1 + axes]);
    row["motion"] = f[2 + axes];
    ordered_json outs = ordered_json::object();
    for (std::size_t c = 3 + axes; c < header.size(); ++c) outs[keys[c - 3 - axes]] = typed(f[c]);
    row["outputs"] = outs;
    rows.push_back(std::move(row));
  }
  return {{meta.kind, info}, {"rows", rows}};
}

std::string merge_sweep_csv(const std::vector<std::pair<std::string, std::string>>& files,
                            const std::vector<std::size_t>& line_shifts) {
  if (files.empty()) throw SpecError("", "merge: no input files");
  Meta first;
  std::string header, meta_line;
  std::map<std::pair<std::size_t, std::size_t>, std::pair<std::string, std::string>> rows;  // key -> (line, file)
  for (std::size_t f = 0; f < files.size(); ++f) {
    const auto& [name, text] = files[f];
    const std::size_t shift = f < line_shifts.size() ? line_shifts[f] : 0;
    const auto line = [&](std::size_t i) { return "line " + std::to_string(i + 1 - shift); };
    bool complete = true;
    const auto lines = lines_of(text, &complete);
    if (lines.size() < 2) throw SpecError("", name + ": missing metadata or header line");
    if (!complete) throw SpecError("", name + ": the last line is cut short (an interrupted shard? rerun it with --resume)");
    const Meta m = parse_meta(lines[0], name);
    if (f == 0) {
      first = m;
      header = current_header(lines[1]);  // old shards (outputs without units) merge to the new header
      meta_line = table_meta(m.kind, m.points, m.rows, m.spec, Shard{});
    } else {
      if (m.kind != first.kind || m.spec != first.spec || m.points != first.points || m.rows != first.rows) {
        throw SpecError("", name + ": comes from another " + first.kind + " spec than " + files[0].first + " (\"" + lines[0] + "\")");
      }
      if (current_header(lines[1]) != header) throw SpecError("", name + ": its header differs from " + files[0].first + "'s");
    }
    const std::size_t axes = axis_columns(split_csv_line(header), name);
    const auto header_fields = split_csv_line(header);
    for (std::size_t i = 2; i < lines.size(); ++i) {
      if (lines[i].empty()) continue;  // a blank line carries no row
      std::pair<std::size_t, std::size_t> key;
      const auto fields = split_csv_line(lines[i]);
      try {
        if (fields.size() != header_fields.size()) throw std::invalid_argument("");
        key = row_key(fields, axes);
      } catch (const std::exception&) {
        throw SpecError("", name + ": " + line(i) + " is not a " + first.kind + " row");
      }
      for (std::size_t c = axes + 3; c < fields.size(); ++c) {
        if (const std::string why = bad_output_cell(header_fields[c], fields[c]); !why.empty()) {
          throw SpecError("", name + ": " + line(i) + ": " + header_fields[c] + ": " + why);
        }
      }
      if (key.first >= first.points) throw SpecError("", name + ": " + line(i) + ": point " + std::to_string(key.first) + " is outside the table");
      const auto [it, inserted] = rows.emplace(key, std::make_pair(lines[i], name));
      if (!inserted) {
        throw SpecError("", name + ": point " + std::to_string(key.first) + " motion " + std::to_string(key.second) +
                                 " is also in " + it->second.second + " (a shard given twice?)");
      }
    }
  }
  // The first missing points, found by walking the sorted keys: the metadata's point count is
  // input too, so nothing is allocated by it (points=1e18 must not become bad_alloc).
  std::string missing;
  std::size_t n_missing = 0, next_point = 0;
  auto note_missing_up_to = [&](std::size_t end) {
    for (; next_point < end && n_missing < 11; ++next_point) {
      if (n_missing++ < 10) missing += (missing.empty() ? "" : ", ") + std::to_string(next_point);
    }
    next_point = std::max(next_point, end);
  };
  for (const auto& [key, v] : rows) {
    note_missing_up_to(key.first);
    next_point = key.first + 1;
  }
  note_missing_up_to(first.points);
  if (n_missing > 0 || rows.size() != first.rows) {
    throw SpecError("", "merge: " + std::to_string(first.rows - std::min(first.rows, rows.size())) + " of " +
                             std::to_string(first.rows) + " rows are missing" +
                             (n_missing ? " (points " + missing + (n_missing > 10 ? ", ..." : "") + ")" : std::string()) +
                             "; is a shard missing or unfinished?");
  }
  std::string out = meta_line + "\n" + header + "\n";
  for (const auto& [key, v] : rows) out += v.first + "\n";
  return out;
}

}  // namespace plinth::cli

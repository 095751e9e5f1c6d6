#include "sweep_run.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "output.hpp"
#include "plinth/objects/intensity.hpp"
#include "sweep_mpi.hpp"
#include "sweep_progress.hpp"

namespace plinth::cli {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// Shortest text that reads back to the same double (std::to_chars): exact round trip, and
// several times faster than printf("%.17g"), which matters for microsecond simulations.
std::string format_double(double x) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : std::string();
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

template <class J>
std::string cell(const J& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.template get<bool>() ? "true" : "false";
  if (v.is_number_float()) {
    const double x = v.template get<double>();
    return std::isfinite(x) ? format_double(x) : "";
  }
  if (v.is_number()) return v.dump();
  if (v.is_string()) return csv_field(v.template get<std::string>());
  return csv_field(v.dump());
}

const ordered_json* find_key(const ordered_json& j, const std::string& key) {
  const ordered_json* cur = &j;
  std::size_t i = 0;
  while (i <= key.size()) {
    const std::size_t dot = std::min(key.find('.', i), key.size());
    const std::string part = key.substr(i, dot - i);
    if (!cur->is_object() || !cur->contains(part)) return nullptr;
    cur = &cur->at(part);
    i = dot + 1;
  }
  return cur;
}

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
  std::size_t points = 0, rows = 0;
  std::string spec;
  std::string shard;  // "" when not a shard
};

Meta parse_meta(const std::string& line, const std::string& origin) {
  const std::string prefix = "# plinth sweep ";
  if (!line.starts_with(prefix)) throw std::runtime_error(origin + ": not a plinth sweep CSV (first line must start with \"" + prefix + "\")");
  Meta m;
  std::istringstream in(line.substr(prefix.size()));
  std::string item;
  while (in >> item) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw std::runtime_error(origin + ": malformed metadata \"" + item + "\"");
    const std::string k = item.substr(0, eq), v = item.substr(eq + 1);
    if (k == "points") m.points = std::stoull(v);
    else if (k == "rows") m.rows = std::stoull(v);
    else if (k == "spec") m.spec = v;
    else if (k == "shard") m.shard = v;
  }
  return m;
}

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
    i = nl + 1;
  }
  if (last_complete) *last_complete = true;
  return out;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The (point, motion_index) key of a data line, for a header with `axes` parameter columns.
std::pair<std::size_t, std::size_t> row_key(const std::vector<std::string>& fields, std::size_t axes) {
  if (fields.size() < axes + 3) throw std::invalid_argument("too few columns");
  return {std::stoull(fields[0]), std::stoull(fields[axes + 1])};
}

std::size_t axis_columns(const std::vector<std::string>& header, const std::string& origin) {
  const auto it = std::find(header.begin(), header.end(), "motion_index");
  if (header.empty() || header[0] != "point" || it == header.end()) {
    throw std::runtime_error(origin + ": the header must start with \"point\" and contain \"motion_index\"");
  }
  return static_cast<std::size_t>(it - header.begin()) - 1;
}

std::string num_cell(double x) { return std::isfinite(x) ? format_double(x) : std::string(); }

}  // namespace

std::string value_cell(const json& value) { return cell(value); }

std::string output_cell(const std::string& key, const SimulationResult& r, const std::vector<BodyPoint>& points) {
  // The frequent keys directly (a sweep of microsecond simulations would otherwise spend most
  // of its time building summaries); tests check them against summary_json.
  if (key == "max_theta_over_alpha") return num_cell(r.max_theta_over_alpha);
  if (key == "max_abs_theta") return num_cell(r.max_abs_theta);
  if (key == "overturned") return r.overturned ? "true" : "false";
  if (key == "overturn_time") return r.overturned ? num_cell(r.overturn_time_s) : std::string();
  if (key == "max_abs_slide") return num_cell(r.max_abs_slide);
  if (key == "residual_slide") return num_cell(r.residual_slide);
  if (key == "slide_path") return num_cell(r.slide_path);
  if (key == "impacts") return std::to_string(r.impacts);
  if (key == "first_mode") return mode_name(r.first_mode);
  if (key == "first_slip_time") return num_cell(r.first_slip_time_s);
  if (key == "first_uplift_time") return num_cell(r.first_uplift_time_s);
  if (key == "peak_abs_acceleration") return num_cell(r.peak_abs_acceleration_mps2);
  if (key == "termination") return termination_name(r.termination);
  if (key == "end_time") return num_cell(r.end_time_s);
  if (key == "time_in_mode.rest") return num_cell(r.time_in_mode.rest);
  if (key == "time_in_mode.slide") return num_cell(r.time_in_mode.slide);
  if (key == "time_in_mode.rock") return num_cell(r.time_in_mode.rock);
  if (key == "time_in_mode.slide_rock") return num_cell(r.time_in_mode.slide_rock);
  if (key == "time_in_mode.flight") return num_cell(r.time_in_mode.flight);
  const ordered_json summary = summary_json(r, points);
  const ordered_json* v = find_key(summary, key);
  return v ? cell(*v) : std::string();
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

std::string sweep_meta(const SweepSpec& sweep, const Shard& shard) {
  std::string m = "# plinth sweep points=" + std::to_string(sweep.points) + " rows=" + std::to_string(sweep.rows) +
                  " spec=" + sweep.hash;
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
    h += csv_field(o);
  }
  return h;
}

std::string sweep_row(const SweepSpec& sweep, std::size_t point, std::size_t motion_index) {
  const SimulateSpec& ps = sweep.point_specs[point];
  std::vector<GroundMotion> own;
  if (sweep.motions_vary) own = parse_simulate_spec(point_json(sweep, point), sweep.base_dir).motions;
  const GroundMotion& motion = sweep.motions_vary ? own.at(motion_index) : sweep.motions.at(motion_index);
  const SimulationResult r = simulate(ps.body, ps.surface, motion, ps.options);

  std::string row = std::to_string(point);
  std::size_t index = point;  // mixed radix, last axis fastest (grid_point without allocating)
  std::size_t cells_at[16];
  const std::size_t A = sweep.axes.size();
  std::vector<std::size_t> many(A > 16 ? A : 0);
  std::size_t* idx = A > 16 ? many.data() : cells_at;
  for (std::size_t k = A; k-- > 0;) {
    idx[k] = index % sweep.axes[k].values.size();
    index /= sweep.axes[k].values.size();
  }
  for (std::size_t k = 0; k < A; ++k) {
    row += ',';
    row += sweep.axes[k].cells[idx[k]];
  }
  row += ',';
  row += std::to_string(motion_index);
  row += ',';
  row += csv_field(motion.name);
  std::optional<IntensityMeasures> im;
  for (const std::string& key : sweep.outputs) {
    row += ',';
    if (key.starts_with("motion.")) {
      if (!im) im = intensity_measures(motion);
      if (key == "motion.pga") row += format_double(im->pga_mps2);
      else if (key == "motion.pga_g") row += format_double(im->pga_mps2 / kStandardGravity);
      else if (key == "motion.pgv") row += format_double(im->pgv_mps);
      else if (key == "motion.duration") row += format_double(im->duration_s);
      continue;
    }
    row += output_cell(key, r, ps.options.points);
  }
  return row;
}

SweepTable run_sweep(const SweepSpec& sweep, const SweepRunOptions& options) {
  validate(options.shard);
  if (options.resume && !options.csv) throw std::invalid_argument("--resume needs --out-csv (the file to resume)");
  const int rank = options.mpi ? options.mpi->rank() : 0;
  const int ranks = options.mpi ? options.mpi->size() : 1;

  SweepTable table;
  table.meta = sweep_meta(sweep, options.shard);
  table.header = sweep_header(sweep);
  table.rows.assign(sweep.rows, std::string());
  auto row_id = [&](std::size_t p, std::size_t k) { return sweep.row_offset[p] + k; };
  auto in_this_shard = [&](std::size_t p) { return p < sweep.points && in_shard(p, options.shard); };

  // Rank 0 owns the CSV: read what a resumed run keeps, then rewrite it with exactly those rows.
  std::FILE* out = nullptr;
  std::string done_text;
  if (rank == 0 && options.csv) {
    if (options.resume && std::filesystem::exists(*options.csv)) {
      const std::string origin = options.csv->string();
      bool complete = true;
      const auto lines = lines_of(slurp(*options.csv), &complete);
      if (lines.size() >= 1 && (lines.size() > 1 || complete)) {
        if (lines[0] != table.meta) {
          throw std::runtime_error(origin + ": cannot resume: it was written for another spec or shard (\"" + lines[0] +
                                   "\", this run is \"" + table.meta + "\")");
        }
        if (lines.size() >= 2 && (lines.size() > 2 || complete) && lines[1] != table.header) {
          throw std::runtime_error(origin + ": cannot resume: its header differs from this spec's");
        }
      }
      const std::size_t axes = sweep.axes.size();
      for (std::size_t i = 2; i < lines.size(); ++i) {
        // An interrupted write leaves at most the last line cut short: drop it.
        if (i + 1 == lines.size() && !complete) break;
        const auto fields = split_csv_line(lines[i]);
        bool ok = fields.size() == 3 + axes + sweep.outputs.size();
        std::size_t p = 0, k = 0;
        if (ok) {
          try {
            std::tie(p, k) = row_key(fields, axes);
            ok = in_this_shard(p) && k < sweep.row_offset[p + 1] - sweep.row_offset[p];
          } catch (const std::exception&) {
            ok = false;
          }
        }
        if (!ok) throw std::runtime_error(origin + ": line " + std::to_string(i + 1) + " is not a row of this sweep");
        table.rows[row_id(p, k)] = lines[i];
        done_text += std::to_string(row_id(p, k)) + "\n";
      }
    }
    std::string kept = table.meta + "\n" + table.header + "\n";
    for (const auto& r : table.rows) {
      if (!r.empty()) kept += r + "\n";
    }
    write_files_atomically({{*options.csv, kept}});
    out = std::fopen(options.csv->c_str(), "ab");
    if (!out) throw std::runtime_error(options.csv->string() + ": cannot open for appending");
  }
  struct Closer {
    std::FILE* f;
    ~Closer() {
      if (f) std::fclose(f);
    }
  } closer{out};
  if (options.mpi) done_text = options.mpi->broadcast(done_text);
  if (rank != 0) {
    std::istringstream in(done_text);
    for (std::size_t id; in >> id;) table.rows[id] = "(done)";  // placeholder: rank 0 holds the text
  }

  // This process's tasks: rows of its shard (and of its rank: every ranks-th point of the shard).
  std::vector<std::pair<std::size_t, std::size_t>> tasks;
  for (std::size_t p = 0; p < sweep.points; ++p) {
    if (!in_this_shard(p)) continue;
    if ((p / static_cast<std::size_t>(options.shard.count)) % static_cast<std::size_t>(ranks) != static_cast<std::size_t>(rank)) continue;
    for (std::size_t k = 0; k < sweep.row_offset[p + 1] - sweep.row_offset[p]; ++k) {
      if (table.rows[row_id(p, k)].empty()) tasks.emplace_back(p, k);
    }
  }
  std::vector<std::string> results(tasks.size());
  ProgressBar bar(tasks.size(), "sweep", options.progress && rank == 0 && isatty(STDERR_FILENO));
  std::string mine;  // rows of a rank > 0, sent to rank 0 at the end
  parallel_for(
      tasks.size(), ParallelOptions{options.threads},
      [&](std::size_t t) { results[t] = sweep_row(sweep, tasks[t].first, tasks[t].second); },
      [&](std::size_t t) {
        const std::string line = results[t] + "\n";
        if (out) {
          // One write and a flush per row: an interruption loses at most the row being written.
          if (std::fwrite(line.data(), 1, line.size(), out) != line.size() || std::fflush(out) != 0) {
            throw std::runtime_error(options.csv->string() + ": write failed");
          }
        }
        if (rank != 0) mine += line;
        table.rows[row_id(tasks[t].first, tasks[t].second)] = std::move(results[t]);
        bar.tick();
      });
  bar.finish();
  table.computed = tasks.size();

  if (options.mpi && ranks > 1) {
    const auto parts = options.mpi->gather(mine);
    for (std::size_t r = 1; r < parts.size(); ++r) {
      for (const std::string& line : lines_of(parts[r])) {
        const auto [p, k] = row_key(split_csv_line(line), sweep.axes.size());
        table.rows[row_id(p, k)] = line;
        ++table.computed;
        if (out) {
          const std::string l = line + "\n";
          std::fwrite(l.data(), 1, l.size(), out);
        }
      }
    }
    if (out) std::fflush(out);
    if (rank != 0) {
      for (auto& r : table.rows) {
        if (r == "(done)") r.clear();
      }
    }
  }

  if (rank == 0 && options.csv) {
    std::fclose(out);
    closer.f = nullptr;
    write_files_atomically({{*options.csv, sweep_csv(table)}});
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
  info["outputs"] = std::vector<std::string>(header.begin() + 3 + static_cast<long>(axes), header.end());
  ordered_json rows = ordered_json::array();
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const auto f = split_csv_line(lines[i]);
    if (f.size() != header.size()) throw std::runtime_error("sweep CSV: line " + std::to_string(i + 1) + " has " + std::to_string(f.size()) + " fields, the header " + std::to_string(header.size()));
    ordered_json row;
    row["point"] = typed(f[0]);
    ordered_json params = ordered_json::object();
    for (std::size_t a = 0; a < axes; ++a) params[header[1 + a]] = typed(f[1 + a]);
    row["parameters"] = params;
    row["motion_index"] = typed(f[1 + axes]);
    row["motion"] = f[2 + axes];
    ordered_json outs = ordered_json::object();
    for (std::size_t c = 3 + axes; c < header.size(); ++c) outs[header[c]] = typed(f[c]);
    row["outputs"] = outs;
    rows.push_back(std::move(row));
  }
  return {{"sweep", info}, {"rows", rows}};
}

std::string merge_sweep_csv(const std::vector<std::pair<std::string, std::string>>& files) {
  if (files.empty()) throw std::runtime_error("merge: no input files");
  Meta first;
  std::string header, meta_line;
  std::map<std::pair<std::size_t, std::size_t>, std::pair<std::string, std::string>> rows;  // key -> (line, file)
  for (std::size_t f = 0; f < files.size(); ++f) {
    const auto& [name, text] = files[f];
    bool complete = true;
    const auto lines = lines_of(text, &complete);
    if (lines.size() < 2) throw std::runtime_error(name + ": missing metadata or header line");
    if (!complete) throw std::runtime_error(name + ": the last line is cut short (an interrupted shard? rerun it with --resume)");
    const Meta m = parse_meta(lines[0], name);
    if (f == 0) {
      first = m;
      header = lines[1];
      meta_line = "# plinth sweep points=" + std::to_string(m.points) + " rows=" + std::to_string(m.rows) + " spec=" + m.spec;
    } else {
      if (m.spec != first.spec || m.points != first.points || m.rows != first.rows) {
        throw std::runtime_error(name + ": comes from another sweep spec than " + files[0].first + " (\"" + lines[0] + "\")");
      }
      if (lines[1] != header) throw std::runtime_error(name + ": its header differs from " + files[0].first + "'s");
    }
    const std::size_t axes = axis_columns(split_csv_line(header), name);
    for (std::size_t i = 2; i < lines.size(); ++i) {
      std::pair<std::size_t, std::size_t> key;
      try {
        key = row_key(split_csv_line(lines[i]), axes);
      } catch (const std::exception&) {
        throw std::runtime_error(name + ": line " + std::to_string(i + 1) + " is not a sweep row");
      }
      if (key.first >= first.points) throw std::runtime_error(name + ": line " + std::to_string(i + 1) + ": point " + std::to_string(key.first) + " is outside the grid");
      const auto [it, inserted] = rows.emplace(key, std::make_pair(lines[i], name));
      if (!inserted) {
        throw std::runtime_error(name + ": point " + std::to_string(key.first) + " motion " + std::to_string(key.second) +
                                 " is also in " + it->second.second + " (a shard given twice?)");
      }
    }
  }
  std::vector<bool> seen(first.points, false);
  for (const auto& [key, v] : rows) seen[key.first] = true;
  std::string missing;
  std::size_t n_missing = 0;
  for (std::size_t p = 0; p < first.points; ++p) {
    if (!seen[p] && n_missing++ < 10) missing += (missing.empty() ? "" : ", ") + std::to_string(p);
  }
  if (n_missing > 0 || rows.size() != first.rows) {
    throw std::runtime_error("merge: " + std::to_string(first.rows - std::min(first.rows, rows.size())) + " of " +
                             std::to_string(first.rows) + " rows are missing" +
                             (n_missing ? " (points " + missing + (n_missing > 10 ? ", ..." : "") + ")" : std::string()) +
                             "; is a shard missing or unfinished?");
  }
  std::string out = meta_line + "\n" + header + "\n";
  for (const auto& [key, v] : rows) out += v.first + "\n";
  return out;
}

}  // namespace plinth::cli

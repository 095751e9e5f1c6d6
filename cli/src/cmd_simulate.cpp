#include "cmd_simulate.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "plinth/spec/result_json.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/optimizer/batch.hpp"
#include "plinth/optimizer/orientation.hpp"
#include "plinth/optimizer/sweep.hpp"
#include "plinth/spec/run_files.hpp"
#include "plinth/spec/spec_options.hpp"
#include "plinth/spec/provenance.hpp"

namespace plinth::cli {

namespace {

namespace fs = std::filesystem;

// The --histories file, written as the simulations run: a regular file goes to "<file>.tmp"
// (renamed into place by commit(), removed if the command fails or is interrupted); an existing
// device or FIFO is written in place, as write_files_atomically does, and so is a symbolic link.
class HistoryFile {
 public:
  explicit HistoryFile(const fs::path& path) : path_(path) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (fs::is_directory(st)) throw std::runtime_error(path.string() + ": is a folder; give a file name");
    fs::path target = path;
    // A symbolic link is written through, not replaced by the renamed temporary (/dev/stdout
    // is one: renaming over it would replace the system's link with a regular file).
    const bool link = fs::is_symlink(fs::symlink_status(path, ec));
    if (!link && !(fs::exists(st) && !fs::is_regular_file(st))) {
      target += ".tmp";
      temporary_ = std::make_unique<TemporaryFile>(target);
    }
    errno = 0;
    file_ = std::fopen(target.c_str(), "wb");
    if (!file_) fail(why());
  }
  ~HistoryFile() {
    if (file_) std::fclose(file_);
  }
  HistoryFile(const HistoryFile&) = delete;
  HistoryFile& operator=(const HistoryFile&) = delete;

  void write(const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail(why());
  }
  void close() {
    std::FILE* f = file_;
    file_ = nullptr;
    if (std::fclose(f) != 0) fail(why());
  }
  // Appends the whole of another (closed) file, in chunks.
  void append_file(const fs::path& part) {
    std::FILE* in = std::fopen(part.c_str(), "rb");
    if (!in) fail(why());
    std::string chunk(1 << 20, '\0');
    for (std::size_t n; (n = std::fread(chunk.data(), 1, chunk.size(), in)) > 0;) write(chunk.substr(0, n));
    const bool read_error = std::ferror(in) != 0;
    std::fclose(in);
    if (read_error) fail("cannot read " + part.string());
  }
  bool is_regular() const { return temporary_ != nullptr; }
  const fs::path& path() const { return path_; }
  const fs::path& written_path() const { return temporary_ ? temporary_->path() : path_; }
  // After every other output is written: the temporary takes the file's name.
  void commit() {
    if (!temporary_) return;
    std::error_code ec;
    fs::rename(temporary_->path(), path_, ec);
    if (ec) {
      throw std::runtime_error(path_.string() + ": cannot rename from " + temporary_->path().string() + ": " +
                               ec.message());
    }
    temporary_->release();
  }

 private:
  static std::string why() { return errno != 0 ? std::strerror(errno) : "write error"; }
  [[noreturn]] void fail(const std::string& why) const {
    if (temporary_) throw std::runtime_error(path_.string() + ": cannot write " + temporary_->path().string() + ": " + why);
    throw std::runtime_error(path_.string() + ": cannot write: " + why);
  }
  fs::path path_;
  std::unique_ptr<TemporaryFile> temporary_;
  std::FILE* file_ = nullptr;
};

// One motion's history rows, streamed to the file in chunks of kRows as the solver produces them:
// 10^7 rows no longer sit in memory. The text of a chunk is history_csv's (or histories_csv's,
// with the motion column) less its header line, so the file is byte for byte the one the whole
// History gave.
class CsvHistorySink final : public HistorySink {
 public:
  // `motion`: the motion column's value (a spec with a list of motions); `header`: this is the
  // file's first motion.
  CsvHistorySink(HistoryFile& file, std::optional<std::string> motion, bool header)
      : file_(file), motion_(std::move(motion)), header_(header) {}
  void columns(const std::vector<std::string>& names) override {
    chunk_.names = names;
    chunk_.columns.assign(names.size(), {});
    for (auto& c : chunk_.columns) c.reserve(kRows);
    if (header_) file_.write(first_line(csv(chunk_)));
  }
  void row(std::span<const double> values) override {
    for (std::size_t i = 0; i < values.size(); ++i) chunk_.columns[i].push_back(values[i]);
    if (chunk_.columns.front().size() >= kRows) flush();
  }
  void flush() {
    if (chunk_.columns.empty() || chunk_.columns.front().empty()) return;
    const std::string text = csv(chunk_);
    file_.write(text.substr(first_line(text).size()));
    for (auto& c : chunk_.columns) c.clear();
  }

 private:
  static constexpr std::size_t kRows = 4096;
  std::string csv(const History& h) const {
    return motion_ ? histories_csv({*motion_}, {h}) : history_csv(h);
  }
  static std::string first_line(const std::string& text) { return text.substr(0, text.find('\n') + 1); }
  HistoryFile& file_;
  std::optional<std::string> motion_;
  bool header_ = false;
  History chunk_;
};

// What each motion's run is: the object's profile and the planar motion it feels (the spec's
// body and motions, or the governing axis and orientation of a pair), under the spec's name.
struct PlanarRuns {
  std::vector<const RigidBody*> bodies;
  const std::vector<GroundMotion>& motions;
};

// The motions on `threads` threads (0: all cores), each streaming its rows as it runs. One
// thread, one motion, or a device or FIFO as the file: straight into the file, motion after
// motion. Otherwise each motion streams to a part file next to it ("<file>.part<i>.tmp"),
// and the parts are appended to the file in motion order as soon as the ones before them are
// complete, so that the file is the one a single thread writes, byte for byte.
std::vector<SimulationResult> simulate_streaming(const SimulateSpec& spec, const PlanarRuns& runs, int threads,
                                                 HistoryFile& file) {
  const std::size_t n = spec.motions.size();
  auto motion_column = [&](std::size_t i) {
    return spec.motion_list ? std::optional(spec.motions[i].name) : std::nullopt;
  };
  std::vector<SimulationResult> results(n);
  const int workers = resolve_threads(threads, n);
  if (workers == 1 || !file.is_regular()) {
    for (std::size_t i = 0; i < n; ++i) {
      CsvHistorySink sink(file, motion_column(i), i == 0);
      results[i] = simulate(*runs.bodies[i], spec.surface, runs.motions[i], spec.options, sink);
      sink.flush();
    }
    return results;
  }
  std::vector<std::unique_ptr<HistoryFile>> parts(n);
  std::vector<char> complete(n, 0);
  std::size_t head = 0;  // the parts before it are in the file
  std::mutex order;
  // A failure stops handing out motions; the parts already written are removed with their
  // HistoryFile objects.
  parallel_for(n, ParallelOptions{workers}, [&](std::size_t i) {
    fs::path part_path = file.path();
    part_path += ".part" + std::to_string(i);
    auto part = std::make_unique<HistoryFile>(part_path);
    CsvHistorySink sink(*part, motion_column(i), i == 0);
    results[i] = simulate(*runs.bodies[i], spec.surface, runs.motions[i], spec.options, sink);
    sink.flush();
    part->close();
    std::lock_guard lock(order);
    parts[i] = std::move(part);
    complete[i] = 1;
    for (; head < n && complete[head]; ++head) {
      file.append_file(parts[head]->written_path());
      parts[head].reset();  // removes the part
    }
  });
  return results;
}

}  // namespace

std::vector<OrientedResult> simulate_orientations(const SimulateSpec& spec, const SimulationOptions& options,
                                                  int threads) {
  std::vector<OrientedResult> out(spec.motions.size());
  const RigidBody& depth = spec.depth_body ? *spec.depth_body : spec.body;
  parallel_for(spec.motions.size(), ParallelOptions{threads}, [&](std::size_t i) {
    out[i] = simulate_oriented(spec.body, depth, spec.surface, spec.motions[i], options, spec.placement);
  });
  return out;
}

// Streamed histories above this size are announced before the run.
constexpr double kHistoryNoteBytes = 1e9;

int run_simulate(const SimulateCommand& cmd) {
  std::vector<OutputFile> outputs;
  if (cmd.out) outputs.push_back({"--out", *cmd.out});
  if (cmd.histories) outputs.push_back({"--histories", *cmd.histories});
  check_outputs(outputs, spec_inputs(cmd.spec));
  // With --histories they stream to the file: no in-memory limit, but it must fit on the disk.
  const SimulateSpec spec = load_simulate_spec(cmd.spec, cmd.histories ? HistoryStorage::Streamed : HistoryStorage::InMemory);
  if (cmd.histories) {
    // A file of gigabytes may be what the user wants, but should not be a surprise (a mistyped
    // history_dt): say its size before the run, on stderr.
    const HistorySize size = check_history_disk_space(spec, *cmd.histories);
    if (size.csv_bytes > kHistoryNoteBytes) {
      std::cerr << "plinth: note: --histories " << cmd.histories->string() << " gets about " << json_fields::num(std::round(size.rows))
                << " rows, up to " << bytes_text(size.csv_bytes) << " of CSV (options.history_dt sets the rows)\n"
                << std::flush;
    }
  }
  // Requested histories stream to their file as each simulation runs (simulate_streaming);
  // without them the motions run on --threads threads and only the summaries are kept.
  const bool stream = cmd.histories && !spec.options.histories.empty();
  std::unique_ptr<HistoryFile> history_file;
  std::vector<SimulationResult> results;
  // A pair, a depth or a placement: the worst orientation and axis of each motion governs; its
  // planar run is the one reported (and streamed).
  const bool oriented = is_oriented(spec);
  std::vector<OrientedResult> orientations;
  std::vector<GroundMotion> planar;  // oriented: what the governing axis of each motion feels
  PlanarRuns runs{std::vector<const RigidBody*>(spec.motions.size(), &spec.body), oriented ? planar : spec.motions};
  if (oriented) {
    SimulationOptions quiet = spec.options;
    if (stream) quiet.histories.clear();
    orientations = simulate_orientations(spec, quiet, cmd.threads);
    for (std::size_t i = 0; i < spec.motions.size(); ++i) {
      const OrientedResult& o = orientations[i];
      if (o.axis == FootprintAxis::Depth && spec.depth_body) runs.bodies[i] = &*spec.depth_body;
      planar.push_back(axis_motion(spec.motions[i], o.orientation_deg, o.axis));
      planar.back().name = spec.motions[i].name;
      if (!stream) results.push_back(o.governing());
    }
  }
  if (stream) {
    history_file = std::make_unique<HistoryFile>(*cmd.histories);
    results = simulate_streaming(spec, runs, cmd.threads, *history_file);
    history_file->close();
    for (std::size_t i = 0; i < orientations.size(); ++i) {
      SimulationResult& r = orientations[i].axis == FootprintAxis::Width ? orientations[i].width : orientations[i].depth;
      r = results[i];
    }
  } else if (!oriented) {
    BatchOptions batch;
    batch.threads = cmd.threads;
    // Numerical failures come back as a termination status inside each result, not as throws.
    results = simulate_each(spec.body, spec.surface, spec.motions, spec.options, batch);
  }

  const std::string text =
      with_provenance(simulation_summary_json(spec, results, oriented ? &orientations : nullptr)).dump(2) + "\n";

  std::vector<std::pair<std::filesystem::path, std::string>> files;
  if (cmd.histories && !stream) {
    // No channel requested: the file holds the header alone, as the empty histories give it.
    std::string csv;
    if (spec.motion_list) {
      std::vector<std::string> names;
      std::vector<History> histories;
      for (std::size_t i = 0; i < results.size(); ++i) {
        names.push_back(spec.motions[i].name);
        histories.push_back(results[i].history);
      }
      csv = histories_csv(names, histories);
    } else {
      csv = history_csv(results.front().history);
    }
    files.emplace_back(*cmd.histories, std::move(csv));
  }
  if (cmd.out) files.emplace_back(*cmd.out, text);
  write_files_atomically(files);
  if (history_file) history_file->commit();
  if (!cmd.out) std::cout << text << std::flush;
  return 0;
}

}  // namespace plinth::cli

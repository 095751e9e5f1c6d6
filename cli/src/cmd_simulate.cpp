#include "cmd_simulate.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "output.hpp"
#include "plinth/optimizer/batch.hpp"
#include "run_files.hpp"
#include "spec_options.hpp"
#include "provenance.hpp"

namespace plinth::cli {

namespace {

namespace fs = std::filesystem;

// The --histories file, written as the simulations run: a regular file goes to "<file>.tmp"
// (renamed into place by commit(), removed if the command fails or is interrupted); an existing
// device or FIFO is written in place, as write_files_atomically does.
class HistoryFile {
 public:
  explicit HistoryFile(const fs::path& path) : path_(path) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (fs::is_directory(st)) throw std::runtime_error(path.string() + ": is a folder; give a file name");
    fs::path target = path;
    if (!(fs::exists(st) && !fs::is_regular_file(st))) {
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

}  // namespace

int run_simulate(const SimulateCommand& cmd) {
  std::vector<OutputFile> outputs;
  if (cmd.out) outputs.push_back({"--out", *cmd.out});
  if (cmd.histories) outputs.push_back({"--histories", *cmd.histories});
  check_outputs(outputs, spec_inputs(cmd.spec));
  const SimulateSpec spec = load_simulate_spec(cmd.spec);
  // Requested histories stream to their file as each simulation runs, motion after motion (the
  // rows must come out in motion order); without them the motions run on --threads threads.
  const bool stream = cmd.histories && !spec.options.histories.empty();
  std::unique_ptr<HistoryFile> history_file;
  std::vector<SimulationResult> results;
  if (stream) {
    history_file = std::make_unique<HistoryFile>(*cmd.histories);
    for (std::size_t i = 0; i < spec.motions.size(); ++i) {
      CsvHistorySink sink(*history_file, spec.motion_list ? std::optional(spec.motions[i].name) : std::nullopt, i == 0);
      results.push_back(simulate(spec.body, spec.surface, spec.motions[i], spec.options, sink));
      sink.flush();
    }
    history_file->close();
  } else {
    BatchOptions batch;
    batch.threads = cmd.threads;
    // Numerical failures come back as a termination status inside each result, not as throws.
    results = simulate_each(spec.body, spec.surface, spec.motions, spec.options, batch);
  }

  nlohmann::ordered_json summary;
  if (spec.motion_list) {
    summary["motions"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < results.size(); ++i) {
      nlohmann::ordered_json entry = {{"name", spec.motions[i].name}};
      entry.update(summary_json(results[i], spec.options.points, spec.options.record_events));
      summary["motions"].push_back(std::move(entry));
    }
  } else {
    summary = summary_json(results.front(), spec.options.points, spec.options.record_events);
  }
  const std::string text = with_provenance(std::move(summary)).dump(2) + "\n";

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

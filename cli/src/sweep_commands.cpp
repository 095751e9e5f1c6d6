// `plinth sweep` and `plinth merge` (docs/sweep.md).
#include "sweep_commands.hpp"

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "plinth/spec/result_json.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/spec/run_files.hpp"
#include "sweep_mpi.hpp"
#include "plinth/report/provenance_line.hpp"
#include "plinth/report/sweep_plots.hpp"
#include "plinth/spec/sweep_run.hpp"
#include "plinth/spec/sweep_spec.hpp"
#include "plinth/spec/provenance.hpp"

namespace plinth::cli {

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("");
    const std::string n = text.substr(slash + 1);
    s.count = std::stoi(n, &used);
    if (used != n.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard \"" + text + "\": expected i/N with 0 <= i < N, e.g. --shard 0/4");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw std::invalid_argument("--shard \"" + text + "\": need 0 <= i < N (shards are numbered from 0)");
  }
  return s;
}

SweepRunOptions table_run_options(int threads, const std::string& shard, const std::optional<std::filesystem::path>& csv,
                                  bool resume, MpiContext& mpi) {
  SweepRunOptions options;
  options.threads = threads;
  if (!shard.empty()) options.shard = parse_shard(shard);
  options.csv = csv;
  options.resume = resume;
  options.transport = &mpi;
  return options;
}

SweepTable run_table_on_ranks(const RowJob& job, const SweepRunOptions& options) {
  try {
    return run_rows(job, options);
  } catch (const std::exception& e) {
    if (options.transport == nullptr || options.transport->size() == 1) throw;
    // The other ranks may be waiting in a collective: end them all.
    std::cerr << "plinth: error (rank " << options.transport->rank() << "): " << e.what() << std::endl;
    options.transport->abort(1);
  }
  return {};
}

void add_resumable_csv(std::vector<OutputFile>& outputs, const std::string& option, const std::filesystem::path& csv) {
  outputs.push_back({option, csv});
  if (writes_sidecar(csv)) outputs.push_back({option, meta_path(csv)});
}

int run_sweep_command(const SweepCommand& cmd) {
  MpiContext mpi;
  // Everything is validated before any simulation: spec, grid points, outputs, shard.
  std::vector<OutputFile> outputs;
  if (cmd.out_csv) add_resumable_csv(outputs, "--out-csv", *cmd.out_csv);
  if (cmd.out_json) outputs.push_back({"--out-json", *cmd.out_json});
  check_outputs(outputs, spec_inputs(cmd.spec));
  if (cmd.plots) check_output_folder("--plots", *cmd.plots);
  const SweepSpec sweep = load_sweep_spec(cmd.spec);
  SweepRunOptions options = table_run_options(cmd.threads, cmd.shard, cmd.out_csv, cmd.resume, mpi);
  options.progress_always = cmd.progress;
  const SweepTable table = run_table_on_ranks(sweep_job(sweep), options);
  if (mpi.rank() != 0) return 0;

  const std::string json_text = with_provenance(sweep_json(sweep_csv(table))).dump(2) + "\n";
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  if (cmd.out_json) files.emplace_back(*cmd.out_json, json_text);
  write_files_atomically(files);
  std::optional<std::filesystem::path> plots = cmd.plots;
  if (!plots && (sweep.shenton_map || !sweep.plots.empty())) {
    const auto& anchor = cmd.out_json ? cmd.out_json : cmd.out_csv;
    if (anchor) plots = anchor->parent_path().empty() ? std::filesystem::path(".") : anchor->parent_path();
    else std::cerr << "plinth: note: the spec asks for plots; give --plots DIR to write them" << std::endl;
  }
  if (plots) report::write_sweep_plots(sweep, table, *plots, report::provenance_line(cmd.spec.string()));
  if (!cmd.out_json && !cmd.out_csv) std::cout << json_text << std::flush;
  return 0;
}

int run_merge_command(const MergeCommand& cmd) {
  std::vector<OutputFile> outputs{{"--out", cmd.out}};
  if (writes_sidecar(cmd.out)) outputs.push_back({"--out", meta_path(cmd.out)});
  if (cmd.out_json) outputs.push_back({"--out-json", *cmd.out_json});
  std::vector<std::filesystem::path> inputs = cmd.inputs;
  for (const auto& p : cmd.inputs) inputs.push_back(meta_path(p));
  check_outputs(outputs, inputs);
  // Each input with its sidecar (or in the earlier one-file layout); the result is written
  // header-first with a sidecar of its own.
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::size_t> line_shifts;
  for (const auto& p : cmd.inputs) {
    std::size_t shift = 0;
    files.emplace_back(p.string(), read_table_text(p, &shift));
    line_shifts.push_back(shift);
  }
  const std::string merged = merge_sweep_csv(files, line_shifts);
  std::vector<std::pair<std::filesystem::path, std::string>> out = table_files(cmd.out, merged);
  if (cmd.out_json) out.emplace_back(*cmd.out_json, with_provenance(sweep_json(merged)).dump(2) + "\n");
  write_files_atomically(out);
  return 0;
}

}  // namespace plinth::cli

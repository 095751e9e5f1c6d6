#pragma once
// `plinth recommend SPEC [--out result.json] [--out-csv per_motion.csv] [--report report.html] [--threads N]
//                       [--progress] [--strict]`
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/recommend.hpp"
#include "plinth/runs/progress.hpp"
#include "plinth/spec/recommend_json.hpp"
#include "plinth/spec/recommend_spec.hpp"
#include "plinth/spec/recommend_record.hpp"
#include "command_line.hpp"

namespace plinth::cli {

struct RecommendCommand {
  std::filesystem::path spec;
  std::optional<std::filesystem::path> out;     // JSON result; stdout when no --out* file is given
  std::optional<std::filesystem::path> out_csv;  // per_motion table as CSV (per_motion_csv)
  std::optional<std::filesystem::path> report;  // self-contained HTML report
  int threads = 0;                              // 0 = all cores
  bool progress = false;  // progress on stderr even when it is not a terminal
  bool strict = false;    // any warning makes the exit code 2 (the outputs are still written)
};

// `plinth recommend` and its options, filling cmd when parsed.
inline CLI::App* add_recommend_command(CLI::App& app, RecommendCommand& cmd) {
  CLI::App* c = app.add_subcommand("recommend", "Recommend the pad friction that keeps SPEC's object out of rocking");
  add_spec_argument(*c, cmd.spec, "JSON spec (docs/spec.md, \"plinth recommend\")");
  c->add_option("--out", cmd.out, "Write the JSON result here instead of stdout");
  c->add_option("--out-csv", cmd.out_csv, "Write the per-motion table as CSV here (no JSON on stdout then)");
  c->add_option("--report", cmd.report, "Write a self-contained HTML report here");
  add_threads_option(*c, cmd.threads, "Threads over motions");
  add_progress_flag(*c, cmd.progress);
  c->add_flag("--strict", cmd.strict, "Exit with code 2 when the result has any warning");
  return c;
}

// What the run read, for the conservation-file record: the spec as typed (`typed`, keys in the
// file's order), `files` hashed, and what a site-defined set or floor filter computed.
RunRecord recommend_run_record(std::string spec_file, nlohmann::ordered_json typed,
                               const std::filesystem::path& base_dir, std::vector<InputFileRecord> files,
                               double gravity_mps2);

// The whole `plinth recommend` JSON: the recommendation, its site checks and the conservation
// record (the CLI and the Python module give the same).
nlohmann::ordered_json recommend_result_json(const RecommendSpec& spec, const Recommendation& r, const RunRecord& run);

// The stages recommend() reports, with their expected share of the work, for the progress line.
std::vector<ProgressStage> recommend_progress_plan(const RecommendSpec& spec);

// Runs the spec and writes its outputs (all or none); prints the warnings on stderr. Returns the
// exit code (0 also when the window is empty: that is an answer, stated in "feasible" and
// "reason"; 2 with `strict` when there is a warning); bad input throws
// SpecError (main maps it to 2).
int run_recommend(const RecommendCommand& cmd);

}  // namespace plinth::cli

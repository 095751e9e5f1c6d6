#include "cmd_recommend.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "plinth/report/recommend_text.hpp"
#include "plinth/spec/result_json.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/report/report_recommend.hpp"
#include "plinth/spec/run_files.hpp"
#include "plinth/spec/provenance.hpp"

namespace plinth::cli {

using nlohmann::ordered_json;

std::vector<ProgressStage> recommend_progress_plan(const RecommendSpec& spec) {
  // Weights in units of "one bound solve of every motion"; measured shares on the examples are
  // rough (a plate search is several window solves, a sensitivity row re-solves only the motions
  // near a bound, the curves are curve_points plain simulations per motion).
  std::vector<ProgressStage> plan;
  if (spec.problem.base_plate) plan.push_back({"plate", 4.0, spec.options.base_plate_points + 6});
  plan.push_back({"bounds", 1.0, 1});
  plan.push_back({"confirm", 0.05, 1});
  plan.push_back({"base_plate", 0.3, 8});  // only when infeasible: the plate that would open it
  if (spec.options.sensitivity) plan.push_back({"sensitivity", 3.0, 10});
  if (spec.options.curve_points > 0) plan.push_back({"curves", 0.5, 1});
  return plan;
}

RunRecord recommend_run_record(std::string spec_file, ordered_json typed, const std::filesystem::path& base_dir,
                               std::vector<InputFileRecord> files, double gravity_mps2) {
  RunRecord run{std::move(spec_file), std::move(typed), std::move(files), {}, {}, gravity_mps2};
  // A site-defined set or a floor filter: what they computed, for the checks beside the answer
  // (the motions are made again from the spec; cheap next to the search).
  if (run.typed.dump().find("\"floor\"") != std::string::npos ||
      (run.typed.contains("motions") && run.typed["motions"].is_object())) {
    MotionSet set = parse_motion_set(nlohmann::json(run.typed), base_dir, gravity_mps2);
    run.site = std::move(set.site);
    run.floors = std::move(set.floors);
  }
  return run;
}

ordered_json recommend_result_json(const RecommendSpec& spec, const Recommendation& r, const RunRecord& run) {
  ordered_json result = recommendation_json(spec, r, report::recommendation_text(spec.problem, r));
  result["site_checks"] = site_checks_json(r, run);
  result["conservation_record"] = conservation_record_json(spec, r, run);
  return result;
}

int run_recommend(const RecommendCommand& cmd) {
  std::vector<OutputFile> outputs;  // checked before the search (run_files.hpp)
  if (cmd.out) outputs.push_back({"--out", *cmd.out});
  if (cmd.out_csv) outputs.push_back({"--out-csv", *cmd.out_csv});
  if (cmd.report) outputs.push_back({"--report", *cmd.report});
  check_outputs(outputs, spec_inputs(cmd.spec));
  RecommendSpec spec = load_recommend_spec(cmd.spec);
  // The conservation-file record: the spec as typed and every file it reads, hashed before the run.
  const RunRecord run = recommend_run_record(cmd.spec.string(), ordered_json::parse(read_input_file(cmd.spec)),
                                             cmd.spec.parent_path().empty() ? "." : cmd.spec.parent_path(),
                                             hash_spec_inputs(cmd.spec), spec.options.simulation.gravity_mps2);
  spec.options.threads = cmd.threads;
  // The report's friction plots need the curves; a spec may ask for its own number of points.
  if (cmd.report && spec.options.curve_points == 0) spec.options.curve_points = 25;
  // On a terminal by default, on request (--progress) into a log.
  ProgressReporter progress(recommend_progress_plan(spec),
                            stderr_progress("recommend", cmd.progress || ::isatty(STDERR_FILENO) == 1));
  spec.options.progress = [&progress](const std::string& stage, double f) { progress.update(stage, f); };
  const Recommendation r = recommend(spec.problem, spec.options);
  spec.options.progress = nullptr;
  progress.finish();

  const std::string text = with_provenance(recommend_result_json(spec, r, run)).dump(2) + "\n";
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  if (cmd.report) files.emplace_back(*cmd.report, report::recommend_report_html(spec, r, run));
  if (cmd.out) files.emplace_back(*cmd.out, text);
  if (cmd.out_csv) files.emplace_back(*cmd.out_csv, per_motion_csv(r, spec.options.simulation.gravity_mps2));
  write_files_atomically(files);
  // The same rule for every command: JSON on stdout only when no --out* file is given.
  if (!cmd.out && !cmd.out_csv) std::cout << text << std::flush;
  for (const auto& w : r.warnings) std::cerr << "plinth: warning [" << w.code << "]: " << w.message << "\n";
  std::cerr << std::flush;
  return cmd.strict && !r.warnings.empty() ? 2 : 0;
}

}  // namespace plinth::cli

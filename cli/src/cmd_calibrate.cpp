#include "cmd_calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <unistd.h>

#include "plinth/spec/result_json.hpp"
#include "plinth/runs/progress.hpp"
#include "plinth/spec/run_files.hpp"
#include "plinth/report/report_calibrate.hpp"
#include "plinth/spec/provenance.hpp"

namespace plinth::cli {

using nlohmann::ordered_json;

std::vector<ProgressStage> calibrate_progress_plan(const CalibrateSpec& spec) {
  // Weights in simulations: one per prescan point; a local fit takes 1 + 2n per iteration (the
  // misfit and its central-difference Jacobian), about 15 iterations on the examples (the
  // fraction of a fit is its iterations over max_iterations, so a fit that converges early
  // jumps to its end); the uncertainty is one Jacobian more.
  const CalibrationOptions& o = spec.options;
  const double per_iteration = 1.0 + 2.0 * static_cast<double>(spec.problem.free.size());
  std::vector<ProgressStage> plan;
  if (o.prescan_points > 0) plan.push_back({"prescan", static_cast<double>(std::max(o.prescan_points, o.multi_starts - 1)), 1});
  plan.push_back({"fit", o.multi_starts * 15.0 * per_iteration, std::max(o.multi_starts, 1)});
  plan.push_back({"uncertainty", per_iteration + 1.0, 1});
  return plan;
}

int run_calibrate(const CalibrateCommand& cmd) {
  std::vector<OutputFile> outputs;
  if (cmd.out) outputs.push_back({"--out", *cmd.out});
  if (cmd.report) outputs.push_back({"--report", *cmd.report});
  check_outputs(outputs, spec_inputs(cmd.spec));
  CalibrateSpec spec = load_calibrate_spec(cmd.spec);
  // On a terminal by default, on request (--progress) into a log, as for recommend.
  ProgressReporter progress(calibrate_progress_plan(spec),
                            stderr_progress("calibrate", cmd.progress || ::isatty(STDERR_FILENO) == 1));
  const std::size_t scan = static_cast<std::size_t>(std::max(spec.options.prescan_points, spec.options.multi_starts - 1));
  spec.options.progress = [&progress, scan](const std::string& stage, double f) {
    // The prescan shows its count of points; the fits their start ("fit 2/4") from the plan.
    if (stage == "prescan") progress.count(stage, static_cast<std::size_t>(std::lround(f * static_cast<double>(scan))), scan);
    else progress.update(stage, f);
  };
  const CalibrationResult r = calibrate(spec.problem, spec.options);
  spec.options.progress = nullptr;
  progress.finish();
  const std::string text = with_provenance(calibration_json(spec, r)).dump(2) + "\n";
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  if (cmd.report) files.emplace_back(*cmd.report, report::calibration_report_html(spec, r));
  if (cmd.out) files.emplace_back(*cmd.out, text);
  write_files_atomically(files);
  if (!cmd.out) std::cout << text << std::flush;
  return r.termination == CalibrationTermination::Failed ? 1 : 0;
}

}  // namespace plinth::cli

#pragma once
// `plinth calibrate SPEC [--out result.json] [--report report.html] [--progress]`
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/spec/calibrate_json.hpp"
#include "plinth/spec/calibrate_spec.hpp"
#include "plinth/runs/progress.hpp"
#include "command_line.hpp"

namespace plinth::cli {

struct CalibrateCommand {
  std::filesystem::path spec;
  std::optional<std::filesystem::path> out;     // JSON result; stdout when absent
  std::optional<std::filesystem::path> report;  // self-contained HTML report (inline SVG plots)
  bool progress = false;  // progress on stderr even when it is not a terminal
};

// `plinth calibrate` and its options, filling cmd when parsed.
inline CLI::App* add_calibrate_command(CLI::App& app, CalibrateCommand& cmd) {
  CLI::App* c = app.add_subcommand("calibrate", "Fit mu_k, e, mu_s and a time shift to SPEC's measured test (Ipopt)");
  add_spec_argument(*c, cmd.spec, "JSON spec (docs/spec.md, \"plinth calibrate\"; docs/calibrate.md)");
  c->add_option("--out", cmd.out, "Write the JSON result here instead of stdout");
  c->add_option("--report", cmd.report, "Write a self-contained HTML report (measured vs fitted plots) here");
  add_progress_flag(*c, cmd.progress);
  return c;
}

// The stages calibrate() reports (prescan, a pass of "fit" per start, uncertainty), weighted in
// simulations, for the one progress reporter (progress.hpp).
std::vector<ProgressStage> calibrate_progress_plan(const CalibrateSpec& spec);

// Runs the calibration and writes its outputs (all or none). Returns 0 when a fit was made
// (also when not converged: see "termination"), 1 when every start failed; bad input throws
// SpecError (main maps it to 2).
int run_calibrate(const CalibrateCommand& cmd);

}  // namespace plinth::cli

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

namespace plinth::cli {

struct CalibrateCommand {
  std::filesystem::path spec;
  std::optional<std::filesystem::path> out;     // JSON result; stdout when absent
  std::optional<std::filesystem::path> report;  // self-contained HTML report (inline SVG plots)
  bool progress = false;  // progress on stderr even when it is not a terminal
};

// The stages calibrate() reports (prescan, a pass of "fit" per start, uncertainty), weighted in
// simulations, for the one progress reporter (progress.hpp).
std::vector<ProgressStage> calibrate_progress_plan(const CalibrateSpec& spec);

// The HTML report: tables and one measured-vs-fitted SVG plot per channel, no external files.
std::string calibration_report_html(const CalibrateSpec& spec, const CalibrationResult& r);

// Runs the calibration and writes its outputs (all or none). Returns 0 when a fit was made
// (also when not converged: see "termination"), 1 when every start failed; bad input throws
// SpecError (main maps it to 2).
int run_calibrate(const CalibrateCommand& cmd);

}  // namespace plinth::cli

#pragma once
// `plinth simulate SPEC [--out FILE] [--histories FILE.csv] [--threads N]`
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "spec_options.hpp"

namespace plinth::cli {

struct SimulateCommand {
  std::filesystem::path spec;
  std::optional<std::filesystem::path> out;        // JSON summary; stdout when absent
  std::optional<std::filesystem::path> histories;  // CSV of the requested histories
  int threads = 0;                                 // 0 = all cores
};

// The JSON summary of a run of `spec` (docs/spec.md "Output"): one object for "motion", a
// {"motions": [...]} list for "motions"; without provenance. Also the Python module's result.
nlohmann::ordered_json simulation_summary_json(const SimulateSpec& spec, const std::vector<SimulationResult>& results);

// Runs the spec and writes its outputs (all or none). Returns the process exit code; throws
// SpecError / MotionReadError for bad input and std::exception for other failures (main maps
// them to exit codes 2 and 1).
int run_simulate(const SimulateCommand& cmd);

}  // namespace plinth::cli

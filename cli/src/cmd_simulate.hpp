#pragma once
// `plinth simulate SPEC [--out FILE] [--histories FILE.csv] [--threads N]`
#include <filesystem>
#include <optional>

namespace plinth::cli {

struct SimulateCommand {
  std::filesystem::path spec;
  std::optional<std::filesystem::path> out;        // JSON summary; stdout when absent
  std::optional<std::filesystem::path> histories;  // CSV of the requested histories
  int threads = 0;                                 // 0 = all cores
};

// Runs the spec and writes its outputs (all or none). Returns the process exit code; throws
// SpecError / MotionReadError for bad input and std::exception for other failures (main maps
// them to exit codes 2 and 1).
int run_simulate(const SimulateCommand& cmd);

}  // namespace plinth::cli

#pragma once
// `plinth simulate SPEC [--out FILE] [--histories FILE.csv] [--threads N]`
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_line.hpp"
#include "plinth/spec/simulate_json.hpp"
#include "plinth/spec/spec_options.hpp"

namespace plinth::cli {

struct SimulateCommand {
  std::filesystem::path spec;
  std::optional<std::filesystem::path> out;        // JSON summary; stdout when absent
  std::optional<std::filesystem::path> histories;  // CSV of the requested histories
  int threads = 0;                                 // 0 = all cores
};

// `plinth simulate` and its options, filling cmd when parsed.
inline CLI::App* add_simulate_command(CLI::App& app, SimulateCommand& cmd) {
  CLI::App* c = app.add_subcommand("simulate", "Simulate the object of SPEC under its motion(s); JSON summary");
  add_spec_argument(*c, cmd.spec, "JSON spec (docs/spec.md)");
  c->add_option("--out", cmd.out, "Write the JSON summary here instead of stdout");
  c->add_option("--histories", cmd.histories, "Write the requested time histories as CSV here");
  add_threads_option(*c, cmd.threads, "Threads over motions");
  return c;
}

// Each motion along both footprint axes at every orientation of the placement (simulate_oriented),
// on `threads` threads (0: all cores); `options` as the spec's, or without histories when they
// stream later. For specs where is_oriented(spec).
std::vector<OrientedResult> simulate_orientations(const SimulateSpec& spec, const SimulationOptions& options,
                                                  int threads);

// Runs the spec and writes its outputs (all or none). Returns the process exit code; throws
// SpecError / MotionReadError for bad input and std::exception for other failures (main maps
// them to exit codes 2 and 1).
int run_simulate(const SimulateCommand& cmd);

}  // namespace plinth::cli

#include "cmd_simulate.hpp"

#include <iostream>

#include "output.hpp"
#include "plinth/optimizer/batch.hpp"
#include "run_files.hpp"
#include "spec_options.hpp"
#include "provenance.hpp"

namespace plinth::cli {

int run_simulate(const SimulateCommand& cmd) {
  std::vector<OutputFile> outputs;
  if (cmd.out) outputs.push_back({"--out", *cmd.out});
  if (cmd.histories) outputs.push_back({"--histories", *cmd.histories});
  check_outputs(outputs, spec_inputs(cmd.spec));
  const SimulateSpec spec = load_simulate_spec(cmd.spec);
  BatchOptions batch;
  batch.threads = cmd.threads;
  // Numerical failures come back as a termination status inside each result, not as throws.
  const std::vector<SimulationResult> results =
      simulate_each(spec.body, spec.surface, spec.motions, spec.options, batch);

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
  if (cmd.histories) {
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
  if (!cmd.out) std::cout << text << std::flush;
  return 0;
}

}  // namespace plinth::cli

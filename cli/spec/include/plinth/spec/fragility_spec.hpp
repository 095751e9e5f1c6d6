#pragma once
// The `plinth fragility` spec (docs/sweep.md): a simulate spec plus a "fragility" section
// (measure, levels and their units, limit states, confidence, bootstrap). Parsing only; every
// error is a plinth::SpecError naming the JSON path.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/sweep.hpp"
#include "plinth/spec/spec_options.hpp"

namespace plinth::cli {

// The fragility spec: a simulate spec plus "fragility" (docs/sweep.md).
struct FragilitySpec {
  std::string hash;  // spec_hash of the whole spec
  SimulateSpec sim;
  FragilityOptions options;   // levels in SI
  std::vector<double> levels; // as written, in `units`
  std::string units;
};
FragilitySpec parse_fragility_spec(const nlohmann::json& spec, const std::filesystem::path& base_dir);

}  // namespace plinth::cli

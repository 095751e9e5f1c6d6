#pragma once
// The result of `plinth fragility` as text (docs/sweep.md): the analysis as JSON and the
// curves' table as CSV, levels in the spec's units.
#include <string>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/sweep.hpp"
#include "plinth/spec/fragility_spec.hpp"

namespace plinth::cli {

// JSON and CSV of a finished analysis.
nlohmann::ordered_json fragility_json(const FragilitySpec& spec, const FragilityResult& result);
std::string fragility_csv(const FragilitySpec& spec, const FragilityResult& result);

}  // namespace plinth::cli

#pragma once
// The result of `plinth simulate` as JSON (docs/spec.md "Output").
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/orientation.hpp"
#include "plinth/spec/spec_options.hpp"

namespace plinth::cli {

// The JSON summary of a run of `spec` (docs/spec.md "Output"): one object for "motion", a
// {"motions": [...]} list for "motions"; without provenance. Also the Python module's result.
// With `orientations` (a pair, a depth or a placement: is_oriented), each motion's entry gains
// its "orientation" block (the governing orientation and axis, both axes' summaries).
nlohmann::ordered_json simulation_summary_json(const SimulateSpec& spec, const std::vector<SimulationResult>& results,
                                               const std::vector<OrientedResult>* orientations = nullptr);

}  // namespace plinth::cli

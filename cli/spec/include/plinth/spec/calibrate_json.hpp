#pragma once
// The result of `plinth calibrate` as JSON (docs/calibrate.md "Output").
#include <nlohmann/json.hpp>

#include "plinth/optimizer/calibrate.hpp"
#include "plinth/spec/calibrate_spec.hpp"

namespace plinth::cli {

// The result as JSON (docs/calibrate.md "Output"); non-identifiable estimates are null.
nlohmann::ordered_json calibration_json(const CalibrateSpec& spec, const CalibrationResult& r);

}  // namespace plinth::cli

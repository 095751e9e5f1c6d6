#pragma once
// The `plinth calibrate` spec (docs/spec.md "plinth calibrate", docs/calibrate.md): object,
// surface (known mu_s), one motion, measured channels, free parameters, window, filter, options.
// Parsing only; every error is a plinth::SpecError naming the JSON path.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/calibrate.hpp"

namespace plinth::cli {

struct CalibrateSpec {
  CalibrationProblem problem;
  CalibrationOptions options;
  std::vector<std::string> units;  // per measured channel, the units of its values in the output
};

CalibrateSpec parse_calibrate_spec(const nlohmann::json& spec, const std::filesystem::path& base_dir);
CalibrateSpec load_calibrate_spec(const std::filesystem::path& path);

}  // namespace plinth::cli

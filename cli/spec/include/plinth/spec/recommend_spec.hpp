#pragma once
// The `plinth recommend` spec (docs/spec.md "recommend"): object, clearance, limits, motions
// (+ scale_to), pad uncertainty, catalogue, base_plate, options. Parsing only; every error is a
// plinth::SpecError naming the JSON path; unknown keys are errors.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/recommend.hpp"

namespace plinth::cli {

struct RecommendSpec {
  RecommendProblem problem;
  RecommendOptions options;
};

// The built-in catalogue (objects/data/pads.json, embedded at build time).
std::vector<PadMaterial> builtin_pad_catalogue();
// A list of {"name", "mu_s_min", "mu_s_max", "source"} entries.
std::vector<PadMaterial> parse_pad_list(const nlohmann::json& j, const std::string& path);

RecommendSpec parse_recommend_spec(const nlohmann::json& spec, const std::filesystem::path& base_dir);
RecommendSpec load_recommend_spec(const std::filesystem::path& path);

}  // namespace plinth::cli

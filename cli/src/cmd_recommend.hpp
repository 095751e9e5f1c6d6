#pragma once
// `plinth recommend SPEC [--out result.json] [--report report.html] [--threads N] [--progress] [--strict]`
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/recommend.hpp"
#include "recommend_spec.hpp"

namespace plinth::cli {

struct RecommendCommand {
  std::filesystem::path spec;
  std::optional<std::filesystem::path> out;     // JSON result; stdout when absent
  std::optional<std::filesystem::path> report;  // self-contained HTML report
  int threads = 0;                              // 0 = all cores
  bool progress = false;  // progress on stderr even when it is not a terminal
  bool strict = false;    // any warning makes the exit code 2 (the outputs are still written)
};

// The result as JSON (docs/recommend.md "Output").
nlohmann::ordered_json recommendation_json(const RecommendSpec& spec, const Recommendation& r);

// Runs the spec and writes its outputs (all or none); prints the warnings on stderr. Returns the
// exit code (0 also when the window is empty: that is an answer, stated in "feasible" and
// "reason"; 2 with `strict` when there is a warning); bad input throws
// SpecError (main maps it to 2).
int run_recommend(const RecommendCommand& cmd);

}  // namespace plinth::cli

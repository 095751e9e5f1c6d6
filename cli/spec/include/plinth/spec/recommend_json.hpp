#pragma once
// The result of `plinth recommend` as text: the recommendation's JSON (docs/recommend.md
// "Output") and the per_motion table as CSV.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/optimizer/recommend.hpp"
#include "plinth/spec/recommend_spec.hpp"

namespace plinth::cli {

// The curator's sentences of a recommendation: written from Recommendation::diagnosis by the
// reporting layer (plinth/report/recommend_text.hpp), printed here as they are.
struct RecommendationText {
  std::string message;                // a few sentences for a curator
  std::string reason;                 // infeasible: why no friction works ("" when feasible)
  std::vector<std::string> remedies;  // infeasible: what would open the window, one clause each
};

// The result as JSON (docs/recommend.md "Output"), with its sentences.
nlohmann::ordered_json recommendation_json(const RecommendSpec& spec, const Recommendation& r,
                                           const RecommendationText& text);

// The per_motion table as a header-first CSV (one row per motion; bounds outside the search
// range as inf / -inf; numbers as the shortest decimal that reads back to the same double).
std::string per_motion_csv(const Recommendation& r, double gravity_mps2);

}  // namespace plinth::cli

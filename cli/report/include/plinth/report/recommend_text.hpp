#pragma once
// The curator's sentences of a recommendation, written from its structured diagnosis
// (Recommendation::diagnosis): the one-line message, and when no friction works the reason and
// the remedies. The JSON result (plinth/spec/recommend_json.hpp), the report and the Python
// module print them (docs/recommend.md "Output").

#include <string>

#include "plinth/optimizer/recommend.hpp"
#include "plinth/spec/recommend_json.hpp"

namespace plinth::report {

// The sentences of `r`, the answer to `problem` (its motions name the culprits, its clearances,
// search range, pad scatter and criterion complete the numbers the diagnosis carries).
cli::RecommendationText recommendation_text(const RecommendProblem& problem, const Recommendation& r);

// One remedy as a clause ("a restraint or mount that holds the object to its support").
std::string remedy_text(const RecommendProblem& problem, const Remedy& remedy);

}  // namespace plinth::report

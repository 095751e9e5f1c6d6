#pragma once
// The curator's HTML report of `plinth recommend`: one self-contained page (inline SVG and CSS,
// no scripts, no network): the recommendation in one sentence, max theta/alpha and max slide
// against mu_s for every motion with the window shaded, the time history of the governing
// motion at the recommended value, and the pad, motion and sensitivity tables.
#include <string>

#include "plinth/optimizer/recommend.hpp"
#include "recommend_spec.hpp"

namespace plinth::cli {

// r.curves should be present (RecommendOptions::curve_points > 0) for the friction plots;
// without them the page says so. Runs one extra simulation for the time history.
std::string recommend_report_html(const RecommendSpec& spec, const Recommendation& r);

}  // namespace plinth::cli

#pragma once
// The curator's HTML report of `plinth recommend`: one self-contained page (inline SVG and CSS,
// no scripts, no network) that opens with "What to do" in plain words (what to put under the
// object, why, how sure), then the pads to buy ranked against the window with the tilting-plane
// acceptance test, the plots (peak rocking and slide against friction with the window shaded,
// the governing motions at the friction where they set the window's edges), the motion and
// sensitivity tables, and the conservation-file record (inputs as typed, plinth version and
// commit, date, spec and record files with their SHA-256, criterion). Prints on A4.
#include <string>

#include "plinth/optimizer/recommend.hpp"
#include "plinth/spec/recommend_record.hpp"
#include "plinth/spec/recommend_spec.hpp"

namespace plinth::report {

// The plain-words "What to do" block (HTML, no headings): exposed for tests.
std::string what_to_do_html(const cli::RecommendSpec& spec, const Recommendation& r);

// r.curves should be present (RecommendOptions::curve_points > 0) for the friction plots;
// without them the page says so. Runs a few extra simulations for the governing motions.
std::string recommend_report_html(const cli::RecommendSpec& spec, const Recommendation& r,
                                  const cli::RunRecord& run = {});

}  // namespace plinth::report

#pragma once
// The curator's HTML report of `plinth recommend`: one self-contained page (inline SVG and CSS,
// no scripts, no network) that opens with "What to do" in plain words (what to put under the
// object, why, how sure), then the pads to buy ranked against the window with the tilting-plane
// acceptance test, the plots (peak rocking and slide against friction with the window shaded,
// the governing motions at the friction where they set the window's edges), the motion and
// sensitivity tables, and the conservation-file record (inputs as typed, plinth version and
// commit, date, spec and record files with their SHA-256, criterion). Prints on A4.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/spec/spec.hpp"
#include "plinth/optimizer/recommend.hpp"
#include "provenance.hpp"
#include "plinth/spec/recommend_spec.hpp"

namespace plinth::cli {

// What the run knows beyond the result: the record of the conservation file.
struct RunRecord {
  std::string spec_file;               // as given on the command line ("" when none)
  nlohmann::ordered_json typed;        // the spec as read, keys in the file's order (inputs as typed)
  std::vector<InputFileRecord> files;  // the spec and every record file it reads, hashed
  // What a site-defined set and the floor filter computed, when the spec has them.
  std::optional<SiteSummary> site;
  std::vector<FloorCheck> floors;
  double gravity_mps2 = kStandardGravity;  // the run's g: the accelerations "in g" are in it
};

// {"site": {method, target, mean_over_target_min/_max, passes_90_percent_rule,
//  mean_pga_at_least_design} or null, "floors": [{motion, ground_pga_g, floor_pfa_g, amplification,
//  demand_ratio, code_demand_ratio, code_above_safeguard_limit}]}: whether the motions the answer
// rests on meet the hazard, and whether a code's floor formula would push the object past the
// safeguard limit where the time history does not.
nlohmann::ordered_json site_checks_json(const Recommendation& r, const RunRecord& run);

// {"description", "object" (as typed), "clearance" (as typed), "spec_file", "files",
//  "criterion": {...}, "plinth_version", "plinth_commit", "date"}.
nlohmann::ordered_json conservation_record_json(const RecommendSpec& spec, const Recommendation& r,
                                                const RunRecord& run);

// The plain-words "What to do" block (HTML, no headings): exposed for tests.
std::string what_to_do_html(const RecommendSpec& spec, const Recommendation& r);

// r.curves should be present (RecommendOptions::curve_points > 0) for the friction plots;
// without them the page says so. Runs a few extra simulations for the governing motions.
std::string recommend_report_html(const RecommendSpec& spec, const Recommendation& r, const RunRecord& run = {});

}  // namespace plinth::cli

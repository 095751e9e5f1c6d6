#pragma once
// What a `plinth recommend` run records beside its answer: the conservation-file record (inputs
// as typed, plinth version, commit and date, the spec and record files with their SHA-256, the
// criterion) and the checks of the motions against the site hazard and the floor, as JSON for
// the result and as text for the report (plinth/report/report_recommend.hpp).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/objects/floor.hpp"
#include "plinth/optimizer/recommend.hpp"
#include "plinth/spec/provenance.hpp"
#include "plinth/spec/recommend_spec.hpp"
#include "plinth/spec/spec.hpp"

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

// The largest demand ratio of the three code formulas for the floor (ASCE 7-16, 7-22, EN 1998-1).
double code_demand_ratio(const FloorCheck& f);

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

// The conservation record as the report prints it: the values of conservation_record_json, those
// "as typed" as their JSON text.
struct ConservationRecordText {
  std::string description;  // the spec's "description" when it is a string, else ""
  std::vector<std::pair<std::string, std::string>> object;  // each key of "object" as typed, its value's JSON
  std::string clearance;  // "clearance" as typed, as JSON; "" when absent
  std::string criterion;  // the "criterion" object, as JSON
  Provenance provenance;
};
ConservationRecordText conservation_record_text(const RecommendSpec& spec, const Recommendation& r,
                                                const RunRecord& run);

}  // namespace plinth::cli

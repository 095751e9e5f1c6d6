#pragma once
// Provenance of every JSON result (issue 19): which plinth made it, from which commit, on
// which day, so that a result file can be traced back to the code that produced it.
#include <nlohmann/json.hpp>

namespace plinth::cli {

// {"plinth_version": "0.1.0", "plinth_commit": "2b8e181c2a9d", "date": "2026-12-17"}.
// The commit is the source tree's at configure time ("unknown" outside git). The date is the
// run's UTC day, or that of $SOURCE_DATE_EPOCH (seconds) when set, so that two runs of a test
// compare byte for byte even across midnight (reproducible-builds convention).
nlohmann::ordered_json provenance();

// The result with the provenance keys appended (an object stays an object).
nlohmann::ordered_json with_provenance(nlohmann::ordered_json result);

}  // namespace plinth::cli

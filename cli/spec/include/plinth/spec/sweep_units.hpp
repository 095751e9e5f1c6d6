#pragma once
// Units in CSV headers: a sweep's or fragility run's CSV names each output column with
// its unit, e.g. `max_abs_slide_m`, `motion.pga_mps2`, `end_time_s`, while the spec's
// `sweep.outputs`, the plots and the JSON keep the summary's own keys (`max_abs_slide`), which
// docs/spec.md documents with their units. Both spellings are accepted in `outputs`, and a CSV
// written before the rename (its header without units) is read by --resume and merge.
#include <string>
#include <vector>

namespace plinth::cli {

// The unit suffix of a summary key or motion measure: "_m", "_s", "_rad", "_mps", "_mps2",
// "_j", or "" for a ratio, a count, a flag, a name or a key not in the table.
std::string output_unit_suffix(const std::string& key);
// The CSV column of an output: key + its unit suffix ("max_abs_slide" -> "max_abs_slide_m").
std::string output_column(const std::string& key);
// The summary key of an output named either way ("max_abs_slide_m" -> "max_abs_slide"; a key
// without a suffix, or whose suffix is not its unit, is returned as it is).
std::string output_key(const std::string& name);
// A sweep or fragility-runs header with every output column after "motion" in the unit-suffixed
// spelling: the header of a CSV written before units were added, as plinth writes it now.
std::vector<std::string> with_unit_columns(std::vector<std::string> header);

}  // namespace plinth::cli

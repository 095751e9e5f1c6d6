#pragma once
// Formatting of simulation results: the JSON summary (SI units, radians; docs/spec.md
// "Output") and time histories as CSV.

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/objects/intensity.hpp"
#include "plinth/objects/number_text.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth::cli {

// JSON has no NaN / inf: "did not happen" (NaN) is null, and an infinite value is null too
// rather than an invalid document.
inline nlohmann::ordered_json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

// A CSV field, quoted (RFC 4180) when it contains a separator, quote or line break.
std::string csv_field(const std::string& s);

// A number's CSV cell: the shortest text that reads back to the same double (number_text:
// exact round trip, and several times faster than printf("%.17g"), which matters for
// microsecond simulations). NaN and infinities append nothing (an empty cell). Inline: the
// sweep's rows call it per cell.
inline void append_number(std::string& out, double x) {
  if (std::isfinite(x)) append_number_text(out, x);
}
// The shortest text that reads back to the same double ("" for NaN and infinities).
std::string number_cell(double x);
// The CSV text of a JSON value (a grid value, a summary entry): numbers as number_cell,
// null empty, strings and anything else csv_field-quoted.
std::string value_cell(const nlohmann::json& value);
std::string value_cell(const nlohmann::ordered_json& value);

// The summary; `points` names the entries of peak_point_acceleration (SimulationOptions::points).
// NaN times (never happened) are null. "events" (possibly empty) only when with_events, i.e.
// when the options asked for them (SimulationOptions::record_events).
nlohmann::ordered_json summary_json(const SimulationResult& result, const std::vector<BodyPoint>& points,
                                    bool with_events = false);

// Header row of names, then one row per sample, every value with 17 significant digits so
// that the CSV round-trips to the same doubles.
std::string history_csv(const History& history);
// Several motions in one table: a first column "motion" with the motion's name.
std::string histories_csv(const std::vector<std::string>& motion_names, const std::vector<History>& histories);

// The motion's measures as `plinth motion info` prints them; pga_g in the run's g (options.gravity).
nlohmann::ordered_json intensity_json(const GroundMotion& motion, const IntensityMeasures& im, double gravity_mps2);

}  // namespace plinth::cli

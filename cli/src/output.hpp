#pragma once
// Formatting of simulation results: the JSON summary (SI units, radians; docs/spec.md
// "Output") and time histories as CSV.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/objects/intensity.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth::cli {

// Stable snake_case names used in every output (independent of the solver's to_string).
std::string mode_name(Mode m);
std::string event_name(EventKind k);
std::string termination_name(Termination t);

// A CSV field, quoted (RFC 4180) when it contains a separator, quote or line break.
std::string csv_field(const std::string& s);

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

// Writes all files or none: each goes to "<file>.tmp" first and is renamed only when every
// one was written (check_outputs, before the run, rules out the failures of a later rename).
// An existing device or FIFO is written in place, before the renames. The temporaries are removed on
// failure and on SIGINT/SIGTERM (run_files.hpp). Throws std::runtime_error naming the file
// and the reason on failure.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

}  // namespace plinth::cli

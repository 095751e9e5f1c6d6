#pragma once
// The `plinth simulate` spec: object, surface, motion(s), options and initial state
// (docs/spec.md). Parsing only; every error is a plinth::SpecError naming the JSON path.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/objects/body.hpp"
#include "plinth/objects/ground_motion.hpp"
#include "plinth/optimizer/orientation.hpp"
#include "plinth/spec/spec_tables.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth::cli {

// "options": {...} -> SimulationOptions. The body is needed for the "top" point
// ({0, top_height}) that the "top_acceleration" history adds.
SimulationOptions parse_simulation_options(const nlohmann::json& j, const RigidBody& body,
                                           const std::string& path = "options");
// The run's g, m/s^2: options.gravity of a spec (default 9.80665), read before the motions so
// that every value in g converts with the same g the simulation uses (one g per run).
double parse_run_gravity(const nlohmann::json& spec);
// "orientation": psi in degrees (the placement is known, |psi| <= 360) or "orientations":
// {"step" (degrees in [0.5, 90]), ...} for the sweep over [0, 180) (docs/spec.md "Orientations");
// `orientations_keys` is the caller's table of "orientations" (recommend adds simulated_per_axis),
// whose other keys the caller reads. Returns true when either key is given.
bool parse_placement(const nlohmann::json& spec, OrientationSweep& sweep, const spec_keys::Keys& orientations_keys);
// "initial": {"theta", "theta_dot", "x", "x_dot"} (all default 0).
InitialState parse_initial_state(const nlohmann::json& j, const std::string& path = "initial");

struct SimulateSpec {
  RigidBody body;
  Surface surface;
  std::vector<GroundMotion> motions;
  SimulationOptions options;
  // True when the spec used "motions" (a list or "default"): the output is then a list even
  // with a single entry, so that its shape follows the spec, not the count.
  bool motion_list = false;
  // The object's two footprint axes and its placement (docs/spec.md "Two horizontal components"):
  // the depth profile (object "depth" / "depth_profile"; nullopt: the same as the width) and
  // "orientation" / "orientations" (placement_given when either key is in the spec).
  std::optional<RigidBody> depth_body;
  OrientationSweep placement;
  bool placement_given = false;
};

// True when each motion runs along both footprint axes (simulate_oriented) instead of one
// planar run: a motion pair, a depth profile or a placement.
bool is_oriented(const SimulateSpec& spec);

// Where a run's histories go: held in memory (at most 2e7 values: options.history_dt names
// the limit), or streamed row by row to `simulate --histories FILE` (no value limit; see
// check_history_disk_space).
enum class HistoryStorage { InMemory, Streamed };

// Top-level keys: object, surface, motion | motions, options, initial, orientation | orientations,
// description.
SimulateSpec parse_simulate_spec(const nlohmann::json& spec, const std::filesystem::path& base_dir,
                                 HistoryStorage storage = HistoryStorage::InMemory);
SimulateSpec load_simulate_spec(const std::filesystem::path& path, HistoryStorage storage = HistoryStorage::InMemory);

// The requested histories' size over all motions: rows, values (rows x columns with t) and an
// upper bound of their CSV's bytes (25 a value, and the motion column).
struct HistorySize {
  double rows = 0, values = 0, csv_bytes = 0;
};
HistorySize history_size(const SimulateSpec& spec);
// Refuses (SpecError naming options.history_dt, exit 2) histories whose CSV may not fit in the
// free space of `file`'s file system; a device or FIFO is not checked. Returns their size.
HistorySize check_history_disk_space(const SimulateSpec& spec, const std::filesystem::path& file);

// Re-reads the sections present in `sections` ("object", "surface", "options", "initial",
// "orientation", "orientations") into
// `spec`, keeps the rest, and checks the result as parse_simulate_spec does: what a sweep point
// costs instead of a whole parse. The options depend on the body, so a new "object" must come
// with the spec's "options" when it has them.
void reparse_sections(SimulateSpec& spec, const nlohmann::json& sections);

// The top-level keys a simulate spec accepts (also used by `plinth motion info SPEC`).
const std::vector<std::string>& simulate_spec_keys();

}  // namespace plinth::cli

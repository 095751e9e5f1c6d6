#pragma once
// The `plinth sweep` spec (docs/sweep.md): a simulate spec plus a "sweep" section whose grid
// names spec fields by JSON path ("surface.mu_s", "motion.frequency", "motions[1].scale"), so
// that any field can vary. Parsing validates every grid point before any simulation runs.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/spec/spec_options.hpp"

namespace plinth::cli {

struct SweepAxis {
  std::string path;                       // as written, e.g. "surface.mu_s"
  std::vector<nlohmann::json> values;     // numbers, or any JSON scalar from a "values" list
  std::vector<std::string> cells;         // the CSV text of each value
  bool motion = false;                    // under "motion"/"motions": motions differ per point
  // A dimensionless motion axis (docs/sweep.md): "<motion>.frequency_ratio" = omega_p / p sets
  // the motion's frequency to ratio * p / (2 pi), "<motion>.amplitude_ratio" = A_p / (g tan alpha)
  // its acceleration amplitude, with p and alpha of the point's body (its corner of smaller
  // alpha), so that a rocking spectrum is a grid in the terms of the pulse closed forms.
  enum class Ratio { None, Frequency, Amplitude } ratio = Ratio::None;
  std::vector<std::string> motion_tokens;  // the motion object the ratio sets, e.g. {"motion"}
  // Further fields that take the same value (a list "path": e.g. mu_s and mu_k together);
  // the CSV column is named after `path`, the first of them.
  std::vector<std::string> linked_paths;
  std::vector<std::vector<std::string>> field_tokens;  // {"surface", "mu_s"}: of `path`, then of each linked path
};

// "plots": line plots of an output against an axis (e.g. a rocking spectrum: max theta/alpha
// against the pulse frequency, one line per amplitude).
struct SweepPlot {
  std::string name;    // file stem
  std::string x;       // an axis path or an output key
  std::string y;       // an output key
  std::string series;  // an axis path ("" = one line per motion)
  bool log_x = false, log_y = false;
};

struct SweepSpec {
  nlohmann::json base;  // the simulate spec without "sweep"
  std::filesystem::path base_dir;
  std::vector<SweepAxis> axes;
  std::vector<std::string> outputs;  // summary keys ("time_in_mode.rock") or motion.* measures
  bool shenton_map = false;
  std::vector<SweepPlot> plots;
  std::size_t points = 0;
  std::vector<std::size_t> row_offset;  // first row of each point; row_offset[points] = rows
  std::size_t rows = 0;
  std::string hash;  // FNV-1a of the whole spec: resume and merge refuse a different spec
  bool motions_vary = false;
  // A pair, a depth profile or a placement at any point: every row is the worst orientation and
  // axis (simulate_oriented), and the outputs end with "orientation_deg" and "axis".
  bool oriented = false;
  // Parsed specs of every point (object, surface, options); their motions are empty unless
  // motions_vary (then they are parsed again per task), and `motions` holds the shared set.
  std::vector<SimulateSpec> point_specs;
  std::vector<GroundMotion> motions;
};

// The outputs when "outputs" is absent.
const std::vector<std::string>& default_sweep_outputs();
// Output keys of oriented sweeps: the governing orientation (degrees) and axis.
const std::vector<std::string>& orientation_output_keys();
// Output keys computed from the row's motion rather than the summary.
const std::vector<std::string>& motion_output_keys();

SweepSpec parse_sweep_spec(const nlohmann::json& spec, const std::filesystem::path& base_dir);
SweepSpec load_sweep_spec(const std::filesystem::path& path);

// FNV-1a of the spec's text (16 hex digits): the "spec=" of a sweep or fragility CSV.
std::string spec_hash(const nlohmann::json& spec);

// Resolves a dotted key ("energy.input") in a summary; nullptr when absent.
const nlohmann::ordered_json* find_key(const nlohmann::ordered_json& j, const std::string& key);

// The spec JSON of one grid point (the base with every axis set to its value).
nlohmann::json point_json(const SweepSpec& sweep, std::size_t point);
// The axis values of a point, one per axis.
std::vector<nlohmann::json> point_values(const SweepSpec& sweep, std::size_t point);
// "surface.mu_s=0.3, object.width=0.2"
std::string describe_point(const SweepSpec& sweep, std::size_t point);

// Values in a levels/grid entry: [..], {"values": [..]} or {"from", "to", "steps", "spacing"}.
std::vector<nlohmann::json> parse_range(const nlohmann::json& j, const std::string& path);

}  // namespace plinth::cli

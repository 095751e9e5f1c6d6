#pragma once
// JSON (de)serialisation and validation of the scene objects. Every error is a SpecError
// whose message starts with the JSON path of the culprit and says what is accepted, e.g.
// "surface.mu_k: 0.5 is larger than mu_s 0.35". Unknown keys are errors.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <optional>

#include <nlohmann/json.hpp>

#include "plinth/objects/body.hpp"
#include "plinth/objects/floor.hpp"
#include "plinth/objects/ground_motion.hpp"
#include "plinth/objects/site.hpp"

namespace plinth {

class SpecError : public std::runtime_error {
 public:
  SpecError(const std::string& path, const std::string& what)
      : std::runtime_error(path.empty() ? what : path + ": " + what), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Parses a JSON text; a syntax error becomes a SpecError naming the line and column.
nlohmann::json parse_json_text(const std::string& text, const std::string& origin);
// Reads and parses a file (missing file, directory, unreadable: SpecError).
nlohmann::json read_json_file(const std::filesystem::path& path);

// The whole text of an input file (a spec, a shard CSV). SpecError naming the file and the
// reason when it is missing, a symlink loop, a folder, not a regular file (a FIFO or device:
// /dev/zero would never end), larger than max_bytes, or unreadable.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{1} << 30;
std::string read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes = kMaxInputFileBytes);

// "object": {"shape": "block", "width", "height", "mass"} or
//           {"shape": "body", "half_width_left", "half_width_right", "cg_height", "mass",
//            "inertia" | "radius_of_gyration", "top_height"}.
RigidBody parse_body(const nlohmann::json& j, const std::string& path = "object");
// The object's two footprint axes (docs/spec.md "object"): the width profile (parse_body) and,
// when given, the depth profile: a block's "depth" (m, full size along the depth axis) or a body's
// "depth_profile" {"half_width_left", "half_width_right", "inertia" | "radius_of_gyration"} (the
// same CG height, mass and top). No depth: a square (or round) footprint, depth = width.
struct BodyAxes {
  RigidBody width;
  std::optional<RigidBody> depth;
};
BodyAxes parse_body_axes(const nlohmann::json& j, const std::string& path = "object");
// "surface": {"mu_s", "mu_k" (default 0.88 mu_s), "restitution": number | "housner"}.
Surface parse_surface(const nlohmann::json& j, const std::string& path = "surface");
// One motion (record, inline, harmonic, pulse types, kanai_tajimi, pair, default_set member).
// base_dir resolves relative record paths. A "default_set" entry expands to several motions,
// hence the vector. A "floor" key filters the motion(s) through the building (floor.hpp); the
// code check of each is appended to `floors` when given. Values in g convert with gravity_mps2,
// the run's g (options.gravity), so that one run has one g.
std::vector<GroundMotion> parse_motion(const nlohmann::json& j, const std::filesystem::path& base_dir,
                                       const std::string& path = "motion", std::vector<FloorCheck>* floors = nullptr,
                                       double gravity_mps2 = kStandardGravity);
// The spec's "motion" (one) or "motions" (a list, the string "default", or an object
// {"site": {...} | "list": [...] | "default", "floor": {...}}); exactly one of them.
std::vector<GroundMotion> parse_motions(const nlohmann::json& spec, const std::filesystem::path& base_dir,
                                        double gravity_mps2 = kStandardGravity);

// What a site-defined set was made from and how it complies (docs/motions.md, "Site hazard").
struct SiteSummary {
  std::string method;                // "synthetic" (spectrum-compatible) or "scaled" (real records)
  TargetSpectrum target;
  PeriodBand band;
  SpectrumCompliance compliance;     // of the ground motions, before any floor (a pair: first components)
  std::optional<SpectrumCompliance> second_compliance;  // pairs: of the second components
  std::vector<double> scale_factors;  // "scaled": one per record
};
// parse_motions with what the hazard and floor parts computed, for reports.
struct MotionSet {
  std::vector<GroundMotion> motions;
  std::optional<SiteSummary> site;
  std::vector<FloorCheck> floors;  // one per motion that went through a floor
};
MotionSet parse_motion_set(const nlohmann::json& spec, const std::filesystem::path& base_dir,
                           double gravity_mps2 = kStandardGravity);

// "floor": {"z_over_h" | "height" + "building_height", "building_period", "damping", "modes",
//           "support": {"period", "damping"}, "tail"} (docs/spec.md).
FloorSpec parse_floor(const nlohmann::json& j, const std::string& path);
// The target spectrum part of a "site" object ("code": "EC8" | "ASCE7" | "table", ...).
TargetSpectrum parse_target_spectrum(const nlohmann::json& j, const std::string& path);
// "site": a target spectrum and either synthetic records or "scale_records" (a list of motion
// objects scaled to it).
// The code spectra (EC8 ag_g, ASCE 7 S_DS / S_D1, a table in g) are in standard g, as the codes
// define them; gravity_mps2 converts the scaled records' own values in g.
MotionSet parse_site(const nlohmann::json& j, const std::filesystem::path& base_dir, const std::string& path,
                     double gravity_mps2 = kStandardGravity);

// Helpers for the other JSON layers (cli, optimizer specs): typed field access with paths.
namespace json_fields {
// Throws SpecError for any key of j not in `allowed`.
void reject_unknown_keys(const nlohmann::json& j, const std::string& path,
                         const std::vector<std::string>& allowed);
const nlohmann::json& require_object(const nlohmann::json& j, const std::string& path);
double get_number(const nlohmann::json& j, const std::string& key, const std::string& path);
double get_number_or(const nlohmann::json& j, const std::string& key, const std::string& path,
                     double fallback);
double get_positive(const nlohmann::json& j, const std::string& key, const std::string& path);
double get_non_negative_or(const nlohmann::json& j, const std::string& key, const std::string& path, double fallback);
// The factor to m/s^2 of j's required "units" ("g", "m/s2", "cm/s2"), which for_key is given in;
// "g" is gravity_mps2, the run's g.
double acceleration_units(const nlohmann::json& j, const std::string& path, const std::string& for_key,
                          double gravity_mps2 = kStandardGravity);
bool get_bool_or(const nlohmann::json& j, const std::string& key, const std::string& path,
                 bool fallback);
std::string get_string(const nlohmann::json& j, const std::string& key, const std::string& path);
std::string join(const std::string& path, const std::string& key);  // "a" + "b" -> "a.b"
std::string index_path(const std::string& path, std::size_t i);      // "a", 2 -> "a[2]"
std::string num(double x);  // a number as error messages print it: shortest round-trip text
}  // namespace json_fields

}  // namespace plinth

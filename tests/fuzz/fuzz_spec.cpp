// libFuzzer target: the JSON spec loader on arbitrary text (scripts/fuzz.sh): parse_json_text,
// objects' parse_body / parse_surface / parse_motions, and cli's parse_simulate_spec (the
// in-memory half of load_simulate_spec). The contract under test: every rejection is a
// SpecError; anything else (another exception, a crash, a sanitizer report, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "plinth/spec/spec.hpp"
#include "plinth/spec/spec_options.hpp"

namespace {

// Record paths resolve against the readers' seed corpus (small files in the repository), so
// seeds can name real records. A path that is absolute or climbs out with ".." could name any
// file on the machine (/dev/zero, a disk image): such inputs are skipped rather than read.
bool names_outside_file(const nlohmann::json& j) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (key == "path" && value.is_string()) {
        const std::string p = value.get<std::string>();
        if (std::filesystem::path(p).is_absolute() || p.find("..") != std::string::npos) return true;
      }
      if (names_outside_file(value)) return true;
    }
  } else if (j.is_array()) {
    for (const auto& value : j)
      if (names_outside_file(value)) return true;
  }
  return false;
}

template <class F>
void expect_spec_error_only(F&& parse) {
  try {
    parse();
  } catch (const plinth::SpecError&) {
    // The documented rejection.
  }
}

// parse_simulate_spec parses the object, the surface, the motion(s), then options and initial:
// an error at one of the last three means the motions were parsed.
bool motions_reached(const std::string& error_path) {
  for (const char* part : {"motion", "options", "initial"})
    if (error_path.rfind(part, 0) == 0) return true;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json spec;
  try {
    spec = plinth::parse_json_text(text, "fuzz.json");
  } catch (const plinth::SpecError&) {
    return 0;
  }
  if (names_outside_file(spec)) return 0;
  const std::filesystem::path base_dir = PLINTH_FUZZ_RECORDS_DIR;
  // The whole spec, then the parts that an earlier error kept it from reaching, so that an
  // error in one part does not hide the others from the fuzzer. Motions are parsed once when
  // possible: a valid motion may take up to 5e7 samples, seconds to generate under ASan.
  std::string failed_at = "-";
  try {
    plinth::cli::parse_simulate_spec(spec, base_dir);
  } catch (const plinth::SpecError& e) {
    failed_at = e.path();
  }
  if (failed_at == "-") return 0;
  if (spec.is_object()) {
    if (spec.contains("object")) expect_spec_error_only([&] { plinth::parse_body(spec.at("object")); });
    if (spec.contains("surface")) expect_spec_error_only([&] { plinth::parse_surface(spec.at("surface")); });
  }
  if (!motions_reached(failed_at)) expect_spec_error_only([&] { plinth::parse_motions(spec, base_dir); });
  return 0;
}

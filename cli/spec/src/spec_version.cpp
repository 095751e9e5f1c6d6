#include "plinth/spec/spec_version.hpp"

#include <charconv>
#include <string>

#include "plinth/spec/spec.hpp"

namespace plinth::cli {

using namespace plinth::spec_keys;

const Keys& spec_meta_keys() {
  static const Keys keys{
      {.name = "$schema", .type = kString, .about = "the JSON Schema of this spec (for editors; `plinth schema KIND`), ignored"},
      {.name = "plinth_version", .type = kString, .about = "the plinth version this spec was written for, \"MAJOR.MINOR[.PATCH]\""},
  };
  return keys;
}

namespace {

// "1.2" or "1.2.3" -> {1, 2}; false for anything else.
bool major_minor(std::string_view text, int& major, int& minor) {
  int parts[3] = {0, 0, 0};
  int n = 0;
  const char* at = text.data();
  const char* end = text.data() + text.size();
  while (n < 3) {
    const auto [next, ec] = std::from_chars(at, end, parts[n]);
    if (ec != std::errc{} || next == at || parts[n] < 0) return false;
    ++n;
    at = next;
    if (at == end) break;
    if (*at != '.') return false;
    ++at;
    if (at == end) return false;
  }
  if (at != end || n < 2) return false;
  major = parts[0];
  minor = parts[1];
  return true;
}

}  // namespace

void check_plinth_version(const nlohmann::json& spec, std::string_view binary_version) {
  if (!spec.is_object() || !spec.contains("plinth_version")) return;
  const nlohmann::json& v = spec.at("plinth_version");
  int major = 0, minor = 0, own_major = 0, own_minor = 0;
  if (!v.is_string() || !major_minor(v.get<std::string>(), major, minor)) {
    throw SpecError("plinth_version", "must be a version string \"MAJOR.MINOR\" or \"MAJOR.MINOR.PATCH\", e.g. \"" +
                                          std::string(binary_version) + "\", got " + v.dump());
  }
  if (!major_minor(binary_version, own_major, own_minor)) return;  // a development build without a version
  if (major > own_major || (major == own_major && minor > own_minor)) {
    throw SpecError("plinth_version",
                    "the spec is written for plinth " + v.get<std::string>() + ", newer than this plinth " +
                        std::string(binary_version) + "; its keys may mean something this version does not know: "
                        "use plinth " + std::to_string(major) + "." + std::to_string(minor) +
                        " or later (or change plinth_version after checking CHANGELOG.md)");
  }
}

void check_plinth_version(const nlohmann::json& spec) { check_plinth_version(spec, PLINTH_VERSION); }

}  // namespace plinth::cli

#include "plinth/spec/spec_keys.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "plinth/spec/spec.hpp"

namespace plinth {

using nlohmann::json;

namespace spec_keys {

std::vector<std::string> names(const Keys& keys) {
  std::vector<std::string> out;
  out.reserve(keys.size());
  for (const Key& k : keys) out.emplace_back(k.name);
  return out;
}

const Key& key(const Keys& keys, std::string_view name) {
  const auto it = std::find_if(keys.begin(), keys.end(), [&](const Key& k) { return k.name == name; });
  if (it == keys.end()) throw std::logic_error("spec key table has no \"" + std::string(name) + "\"");
  return *it;
}

json value_schema(const Key& k) {
  json s = json::object();
  json types = json::array();
  for (const auto& [bit, name] : {std::pair{kNumber, "number"}, {kInteger, "integer"}, {kString, "string"},
                                  {kBoolean, "boolean"}, {kObject, "object"}, {kArray, "array"}}) {
    if (k.type & bit) types.push_back(name);
  }
  if (types.size() == 1) s["type"] = types[0];
  else if (!types.empty()) s["type"] = types;
  if (std::isfinite(k.min)) s[k.min_exclusive ? "exclusiveMinimum" : "minimum"] = k.min;
  if (std::isfinite(k.max)) s[k.max_exclusive ? "exclusiveMaximum" : "maximum"] = k.max;
  if (!k.values.empty()) {
    json accepted = json::array();
    for (std::string_view v : k.values) accepted.push_back(std::string(v));
    if (k.type == kString) {
      s["enum"] = accepted;
    } else {
      // A number or one of these strings (restitution: a number in [0, 1] or "housner").
      json as_string{{"type", "string"}, {"enum", accepted}};
      json as_other = s;
      as_other["type"] = json::array();
      for (const auto& t : types) {
        if (t != "string") as_other["type"].push_back(t);
      }
      s = json{{"anyOf", json::array({as_other, as_string})}};
    }
  }
  if (!k.about.empty()) {
    std::string about(k.about);
    if (!k.unit.empty()) about += " (" + std::string(k.unit) + ")";
    s["description"] = about;
  }
  return s;
}

json object_schema(const Keys& keys, std::string_view about) {
  json s{{"type", "object"}, {"properties", json::object()}, {"additionalProperties", false}};
  json required = json::array();
  for (const Key& k : keys) {
    s["properties"][std::string(k.name)] = value_schema(k);
    if (k.required) required.push_back(std::string(k.name));
  }
  if (!required.empty()) s["required"] = required;
  if (!about.empty()) s["description"] = std::string(about);
  return s;
}

}  // namespace spec_keys

namespace json_fields {

void reject_keys_outside(const json& j, const std::string& path, const spec_keys::Keys& allowed) {
  reject_unknown_keys(j, path, spec_keys::names(allowed));
}

double get_ranged(const json& j, const spec_keys::Key& k, const std::string& path, double fallback) {
  const std::string name(k.name);
  if (!j.contains(name) && !k.required) return fallback;
  const double x = get_number(j, name, path);
  const std::string where = join(path, name);
  // The messages of docs/spec.md: "> 0" and ">= 0" first, then the range with its unit.
  if (k.min == 0.0 && k.min_exclusive && !(x > 0.0)) {
    std::ostringstream os;
    os << "must be positive, got " << x;
    throw SpecError(where, os.str());
  }
  if (k.min == 0.0 && !k.min_exclusive && x < 0.0) throw SpecError(where, "must be zero or positive, got " + num(x));
  if (k.min > 0.0 && !(x > 0.0)) {
    std::ostringstream os;
    os << "must be positive, got " << x;
    throw SpecError(where, os.str());
  }
  const bool above = k.min_exclusive ? x > k.min : x >= k.min;
  const bool below = k.max_exclusive ? x < k.max : x <= k.max;
  if (!(above && below)) {
    const std::string range = std::string(k.min_exclusive ? "(" : "[") + num(k.min) + ", " + num(k.max) +
                              (k.max_exclusive ? ")" : "]");
    if (!k.unit.empty()) {
      const std::string unit(k.unit);
      throw SpecError(where, num(x) + " " + unit + " is outside the accepted range " + range + " " + unit +
                                 " (docs/spec.md, Ranges); check the units");
    }
    throw SpecError(where, "must be in " + range + ", got " + num(x));
  }
  return x;
}

}  // namespace json_fields

}  // namespace plinth

#pragma once
// The keys a spec object accepts, as data: one table per JSON object of the spec format
// (docs/spec.md). The parsers reject unknown keys and check numeric ranges from these tables,
// and `plinth schema` writes its JSON Schema from the same tables, so that the two cannot
// drift. Adding a key is one line in the table next to the parser that reads it.

#include <concepts>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/objects/range.hpp"

namespace plinth::spec_keys {

// JSON types a key accepts (a bit set: restitution is a number or a string).
enum Type : unsigned {
  kAny = 0,
  kNumber = 1u << 0,
  kInteger = 1u << 1,  // a whole number (JSON Schema "integer": 2e5 counts)
  kString = 1u << 2,
  kBoolean = 1u << 3,
  kObject = 1u << 4,
  kArray = 1u << 5,
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct Key {
  std::string_view name;
  unsigned type = kAny;
  bool required = false;
  // Numbers: the accepted range; exclusive ends for "> 0" and "(0, 1)".
  double min = -kUnbounded;
  double max = kUnbounded;
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::string_view unit{};               // in range messages ("m", "kg")
  std::vector<std::string_view> values{};  // strings: the accepted values (empty: any string)
  std::string_view about{};              // one line for the schema's "description"
};

using Keys = std::vector<Key>;

// k with the accepted range of its option, stated once beside the option (plinth/objects/range.hpp)
// so that the table, its messages and schema, and the option's validate() agree.
inline Key with_range(Key k, const Range& r) {
  k.min = r.min;
  k.max = r.max;
  k.min_exclusive = r.min_exclusive;
  k.max_exclusive = r.max_exclusive;
  return k;
}

// The key names of a table, in table order (the "accepted keys here" of error messages).
std::vector<std::string> names(const Keys& keys);
// The entry for `name`; std::logic_error when the table has none (a parser/table mismatch).
const Key& key(const Keys& keys, std::string_view name);
// The JSON Schema (draft 2020-12) of one key's value: type, range, accepted strings.
nlohmann::json value_schema(const Key& k);
// {"type": "object", "properties": ..., "required": ..., "additionalProperties": false}.
nlohmann::json object_schema(const Keys& keys, std::string_view about = {});

// --- the tables of objects/ (objects/src/spec.cpp, spec_site.cpp) ---------------------
const Keys& block_keys();     // "object" with "shape": "block"
const Keys& body_keys();      // "object" with "shape": "body"
const Keys& surface_keys();   // "surface"
// "object" where both footprint axes are read (parse_body_axes): a block's "depth", a body's
// "depth_profile" (its own half-widths and inertia; CG height, mass and top shared).
const Keys& block_axes_keys();
const Keys& body_axes_keys();
const Keys& depth_profile_keys();
// One motion object of each type; `vertical` is false inside "vertical" (no nesting, no floor).
const Keys& motion_keys(std::string_view type, bool vertical);
// The motion types, "pair" and "default_set" last (neither is accepted inside "vertical").
const std::vector<std::string_view>& motion_types();
const Keys& motion_set_keys();  // "motions": {"site" | "list", "floor"}

}  // namespace plinth::spec_keys

namespace plinth::json_fields {
// Throws SpecError(path.key) for any key of j not in the table.
void reject_keys_outside(const nlohmann::json& j, const std::string& path, const spec_keys::Keys& allowed);
// The same under the name of the list form (spec.hpp). A template, so that a braced list of
// names, reject_unknown_keys(j, path, {"a", "b"}), still means the list form.
template <class Table>
  requires std::same_as<Table, spec_keys::Keys>
void reject_unknown_keys(const nlohmann::json& j, const std::string& path, const Table& allowed) {
  reject_keys_outside(j, path, allowed);
}
// The number j[k.name] (k.required: SpecError when absent; else `fallback`), checked against
// the table's range with the message of docs/spec.md ("must be positive, got -1").
double get_ranged(const nlohmann::json& j, const spec_keys::Key& k, const std::string& path, double fallback = 0.0);
}  // namespace plinth::json_fields

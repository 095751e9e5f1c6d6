#pragma once
// `plinth schema [simulate|recommend|calibrate|sweep|fragility]`: the JSON Schema (draft
// 2020-12) of a spec kind, written from the key tables the parsers validate with
// (spec_keys.hpp, spec_tables.hpp), for editors and other validators.
// The schema is the parsers' key lists, types, accepted strings and numeric ranges; rules that
// join keys ("exactly one of dt and time", mu_k <= mu_s, a file that must exist) stay with
// the parsers, so a spec the schema accepts can still be refused by plinth, never the reverse.
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace plinth::cli {

// "simulate", "recommend", "calibrate", "sweep", "fragility". Inline: the `plinth` front
// lists them without linking the tables (which pull in the optimisation commands).
inline const std::vector<std::string>& schema_kinds() {
  static const std::vector<std::string> kinds{"simulate", "recommend", "calibrate", "sweep", "fragility"};
  return kinds;
}

// The schema of one kind; std::invalid_argument for any other name.
nlohmann::json spec_schema(std::string_view kind);

}  // namespace plinth::cli

#pragma once
// One table of {value, name} per enum, next to the enum, drives both directions: the enum's
// to_string() (results, messages) and from_string<E>() (the spec parsers), and the list of
// accepted names a parser's error message shows. Each enum's header defines
//   inline constexpr std::array<EnumName<E>, N> kENames{...};
//   constexpr const auto& enum_names(E) { return kENames; }   // found by from_string<E>
//   inline const char* to_string(E v) { return name_in(kENames, v); }

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace plinth {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

// v's name; "?" for a value outside the table (a cast from a bad integer).
template <class E, std::size_t N>
constexpr const char* name_in(const std::array<EnumName<E>, N>& table, E v) {
  for (const auto& row : table)
    if (row.value == v) return row.name;
  return "?";
}

// The value named `name` exactly (case-sensitive), or nothing.
template <class E>
constexpr std::optional<E> from_string(std::string_view name) {
  for (const auto& row : enum_names(E{}))
    if (name == row.name) return row.value;
  return std::nullopt;
}

// The names in table order, each quoted and joined by `separator`: "\"linear\", \"log\"".
template <class E>
std::string quoted_names(std::string_view separator = ", ") {
  std::string out;
  for (const auto& row : enum_names(E{})) {
    if (!out.empty()) out += separator;
    out += '"';
    out += row.name;
    out += '"';
  }
  return out;
}

}  // namespace plinth

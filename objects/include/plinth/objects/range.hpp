#pragma once
// The accepted values of one numeric option, stated once next to the Options struct it bounds
// and read by both sides that check it: the struct's validate() and the spec's key table (whose
// messages and JSON Schema follow from it), so that the library and the spec cannot disagree.

#include <cmath>
#include <limits>
#include <string>

#include "plinth/objects/number_text.hpp"

namespace plinth {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  // "(0, ..." rather than "[0, ..."
  bool max_exclusive = false;

  // NaN is never inside.
  constexpr bool contains(double x) const {
    return (min_exclusive ? x > min : x >= min) && (max_exclusive ? x < max : x <= max);
  }
  // "(0, 0.05]", "[2, 200]", "[1, inf)": the ends as the shortest text that reads back.
  std::string text() const {
    // Appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "(" + std::string.
    std::string s(1, min_exclusive || std::isinf(min) ? '(' : '[');
    append_number_text(s, min);
    s += ", ";
    append_number_text(s, max);
    s += max_exclusive || std::isinf(max) ? ')' : ']';
    return s;
  }
};

}  // namespace plinth

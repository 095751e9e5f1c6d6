#pragma once
// Internal: the numbers in the recommender's sentences (validate(), reason,
// remedies, message): C++ stream formatting at `digits` significant digits.

#include <sstream>
#include <string>

namespace plinth::detail {

inline std::string fmt(double x, int digits = 3) {
  std::ostringstream os;
  os.precision(digits);
  os << x;
  return os.str();
}

}  // namespace plinth::detail

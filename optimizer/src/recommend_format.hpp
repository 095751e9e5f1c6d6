#pragma once
// Internal: the numbers in the recommender's sentences (validate(), reason, remedies, message,
// warnings): `digits` significant digits, printf's "%.{digits}g".

#include <string>

#include "plinth/objects/number_text.hpp"

namespace plinth::detail {

// Not inlined: gcc 12 then warns falsely (-Wrestrict) on "text" + fmt(x) in the callers.
[[gnu::noinline]] inline std::string fmt(double x, int digits = 3) { return number_text(x, Significant{digits}); }

}  // namespace plinth::detail

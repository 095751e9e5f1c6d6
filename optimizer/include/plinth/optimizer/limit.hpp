#pragma once
// What closes a motion or a side of a friction window: the recommender's results carry it as
// this enum; the JSON, CSV and report spell it with to_string() (docs/recommend.md "Output").

#include <array>
#include <string_view>
#include <utility>

namespace plinth {

enum class Limit {
  None,               // nothing broken
  Uplift,             // any uplift (no theta limit given)
  ThetaOverAlpha,     // max |theta| / alpha above limits.max_theta_over_alpha, or overturned
  Acceleration,       // peak absolute acceleration above limits.max_acceleration
  EnlargedSlideRock,  // the seed's eq. 3.2 closes a harmonic motion (rigid criterion)
  Safeguard,          // D above b_eff / (FS h)
  Clearance,          // the slide exceeds the clearance
  NumericalFailure,   // a run ended in a numerical failure or the event cap (counted as failing)
  SearchBound,        // nothing: the search range closes the window
};

// The one table of the names, for to_string and from_string (None is the empty string, which
// the JSON writes as null).
inline constexpr std::array<std::pair<Limit, std::string_view>, 9> kLimitNames{{
    {Limit::None, ""},
    {Limit::Uplift, "uplift"},
    {Limit::ThetaOverAlpha, "theta_over_alpha"},
    {Limit::Acceleration, "acceleration"},
    {Limit::EnlargedSlideRock, "enlarged_slide_rock"},
    {Limit::Safeguard, "safeguard"},
    {Limit::Clearance, "clearance"},
    {Limit::NumericalFailure, "numerical_failure"},
    {Limit::SearchBound, "search_bound"},
}};

constexpr const char* to_string(Limit l) {
  for (const auto& [limit, name] : kLimitNames) {
    if (limit == l) return name.data();
  }
  return "";
}

// The limit spelt `name` (to_string's inverse); false, and `out` unchanged, for any other text.
constexpr bool from_string(std::string_view name, Limit& out) {
  for (const auto& [limit, text] : kLimitNames) {
    if (text == name) {
      out = limit;
      return true;
    }
  }
  return false;
}

// A limit closed by geometry alone (no friction helps): the safeguard criterion or eq. 3.2.
constexpr bool closed_by_geometry(Limit l) { return l == Limit::Safeguard || l == Limit::EnlargedSlideRock; }

}  // namespace plinth

#pragma once
// Internal: what closes a motion or a window side, as the recommender passes it around. The JSON
// and the public result structs keep the strings of to_string().

#include <string>

namespace plinth::detail {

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

inline const char* to_string(Limit l) {
  switch (l) {
    case Limit::None: return "";
    case Limit::Uplift: return "uplift";
    case Limit::ThetaOverAlpha: return "theta_over_alpha";
    case Limit::Acceleration: return "acceleration";
    case Limit::EnlargedSlideRock: return "enlarged_slide_rock";
    case Limit::Safeguard: return "safeguard";
    case Limit::Clearance: return "clearance";
    case Limit::NumericalFailure: return "numerical_failure";
    case Limit::SearchBound: return "search_bound";
  }
  return "";
}

// A limit closed by geometry alone (no friction helps): the safeguard criterion or eq. 3.2.
inline bool closed_by_geometry(Limit l) { return l == Limit::Safeguard || l == Limit::EnlargedSlideRock; }

}  // namespace plinth::detail

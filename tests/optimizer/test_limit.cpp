// What closes a window, as data: the Limit names (one table for to_string and from_string) and
// the recommender's result, which carries a diagnosis and no sentences.

#include <gtest/gtest.h>

#include <string>

#include "plinth/optimizer/recommend.hpp"

namespace plinth {
namespace {

// The optimizer composes no prose: the result's sentences are the reporting layer's
// (plinth/report/recommend_text.hpp), so these members must not exist.
template <class R>
concept CarriesProse = requires(R r) { r.message; } || requires(R r) { r.reason; } || requires(R r) { r.remedies; };
static_assert(!CarriesProse<Recommendation>);

TEST(Limit, NamesAreTheJsonSpellingsAndReadBack) {
  // The strings the JSON, CSV and report have always printed (docs/recommend.md "Output").
  const std::pair<Limit, std::string> spelled[] = {
      {Limit::None, ""},
      {Limit::Uplift, "uplift"},
      {Limit::ThetaOverAlpha, "theta_over_alpha"},
      {Limit::Acceleration, "acceleration"},
      {Limit::EnlargedSlideRock, "enlarged_slide_rock"},
      {Limit::Safeguard, "safeguard"},
      {Limit::Clearance, "clearance"},
      {Limit::NumericalFailure, "numerical_failure"},
      {Limit::SearchBound, "search_bound"},
  };
  ASSERT_EQ(std::size(spelled), kLimitNames.size());
  for (const auto& [limit, name] : spelled) {
    EXPECT_EQ(to_string(limit), name);
    Limit back = Limit::SearchBound == limit ? Limit::None : Limit::SearchBound;
    ASSERT_TRUE(from_string(name, back)) << name;
    EXPECT_EQ(back, limit) << name;
  }
  Limit untouched = Limit::Clearance;
  EXPECT_FALSE(from_string("Uplift", untouched));  // exact spelling only
  EXPECT_FALSE(from_string("rocking", untouched));
  EXPECT_EQ(untouched, Limit::Clearance);
}

}  // namespace
}  // namespace plinth

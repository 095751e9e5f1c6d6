// The solver's and optimizer's enum name tables: one table per enum drives to_string and
// from_string (plinth/objects/enum_names.hpp); the names are the JSON and CSV vocabulary.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "plinth/optimizer/calibrate.hpp"
#include "plinth/optimizer/orientation.hpp"
#include "plinth/optimizer/recommend.hpp"
#include "plinth/optimizer/sweep.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth {
namespace {

template <class E>
void expect_round_trip() {
  std::set<std::string> names;
  for (const auto& row : enum_names(E{})) {
    EXPECT_STREQ(to_string(row.value), row.name);
    EXPECT_EQ(from_string<E>(row.name), row.value) << row.name;
    EXPECT_TRUE(names.insert(row.name).second) << "duplicate name " << row.name;
  }
  EXPECT_EQ(from_string<E>("no such name"), std::nullopt);
}

TEST(EnumNames, SolverAndOptimizerTablesRoundTrip) {
  expect_round_trip<Mode>();
  expect_round_trip<RockingModel>();
  expect_round_trip<EventKind>();
  expect_round_trip<Channel>();
  expect_round_trip<Termination>();
  expect_round_trip<FootprintAxis>();
  expect_round_trip<Spacing>();
  expect_round_trip<FitStatus>();
  expect_round_trip<IntensityKind>();
  expect_round_trip<LimitKind>();
  expect_round_trip<CalibrationParameter>();
  expect_round_trip<CalibrationTermination>();
  expect_round_trip<UpliftCriterion>();
}

// Every value of the enums whose every value has a name is in its table (the enum's last
// value is the table's last row, in declaration order).
TEST(EnumNames, TablesCoverEveryValue) {
  EXPECT_EQ(kModeNames.size(), static_cast<std::size_t>(Mode::Flight) + 1);
  EXPECT_EQ(kEventKindNames.size(), static_cast<std::size_t>(EventKind::EndOfMotion) + 1);
  EXPECT_EQ(kTerminationNames.size(), static_cast<std::size_t>(Termination::NumericalFailure) + 1);
  EXPECT_EQ(kFitStatusNames.size(), static_cast<std::size_t>(FitStatus::NotConverged) + 1);
  EXPECT_EQ(kLimitKindNames.size(), static_cast<std::size_t>(LimitKind::Slide) + 1);
  for (std::size_t i = 0; i < kModeNames.size(); ++i) EXPECT_EQ(static_cast<std::size_t>(kModeNames[i].value), i);
  for (std::size_t i = 0; i < kEventKindNames.size(); ++i) EXPECT_EQ(static_cast<std::size_t>(kEventKindNames[i].value), i);
  // A point's acceleration is named after its point, not by the table.
  EXPECT_STREQ(to_string(Channel::PointAcceleration), "?");
  EXPECT_EQ(kChannelNames.size(), static_cast<std::size_t>(Channel::GroundAcceleration));
}

}  // namespace
}  // namespace plinth

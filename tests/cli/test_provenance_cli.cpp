// Every JSON result says which plinth made it, from which commit, on which day.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ctime>
#include <filesystem>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace {

using ::testing::HasSubstr;
using namespace plinth::testing;

const std::string kExamples = (std::filesystem::path(PLINTH_SOURCE_DIR) / "examples").string();

TEST(CliProvenance, ResultsCarryVersionCommitAndDate) {
  const RunResult version = run_plinth("--version");
  ASSERT_EQ(version.code, 0);
  for (const std::string& command :
       {"simulate " + quote(kExamples + "/seed_sliding_cp1.json"), "recommend " + quote(kExamples + "/recommend_default.json"),
        "motion info " + quote(kExamples + "/seed_sliding_cp1.json")}) {
    // 86400 s after the epoch is 1970-01-02 (UTC): the date comes from SOURCE_DATE_EPOCH.
    const RunResult r = run_shell("SOURCE_DATE_EPOCH=86400 " + quote(PLINTH_BINARY) + " " + command);
    ASSERT_EQ(r.code, 0) << command << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ("plinth " + j.at("plinth_version").get<std::string>() + "\n", version.out) << command;
    EXPECT_TRUE(std::regex_match(j.at("plinth_commit").get<std::string>(), std::regex("[0-9a-f]{12}|unknown")))
        << command;
    EXPECT_EQ(j.at("date"), "1970-01-02") << command;
  }
}

TEST(CliProvenance, WithoutSourceDateEpochTheDateIsTodayUtc) {
  const std::time_t before = std::time(nullptr);
  const RunResult r = run_shell("env -u SOURCE_DATE_EPOCH " + quote(PLINTH_BINARY) + " simulate " +
                                quote(kExamples + "/seed_sliding_cp1.json"));
  const std::time_t after = std::time(nullptr);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto day = [](std::time_t t) {
    std::tm utc{};
    gmtime_r(&t, &utc);
    char s[16];
    std::strftime(s, sizeof s, "%Y-%m-%d", &utc);
    return std::string(s);
  };
  const std::string date = nlohmann::json::parse(r.out).at("date");
  EXPECT_TRUE(date == day(before) || date == day(after)) << date;  // either side of a midnight
}

}  // namespace

// Start-up: the `plinth` front runs simulate without loading the optimisation stack,
// and hands every other command to plinth-full next to it with the same arguments and result.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_helpers.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace plinth::testing;

const std::filesystem::path kFront = PLINTH_BINARY;
const std::filesystem::path kFull = kFront.parent_path() / "plinth-full";

std::string needed(const std::filesystem::path& binary) {
  const RunResult r = run_shell("readelf -d " + quote(binary.string()) + " | grep NEEDED");
  return r.out;
}

TEST(CliStartup, TheFrontLinksNoOptimisationLibraries) {
  const std::string front = needed(kFront), full = needed(kFull);
  if (front.find("libplinth_cli") != std::string::npos)
    GTEST_SKIP() << "shared plinth libraries (BUILD_SHARED_LIBS): the front loads them all";
  ASSERT_THAT(full, HasSubstr("libstdc++")) << "readelf missing?";
  if (front.empty()) {
    // The static front (cli/CMakeLists.txt): no program interpreter, so no library at all.
    const RunResult headers = run_shell("readelf -l " + quote(kFront.string()));
    ASSERT_EQ(headers.code, 0);
    EXPECT_THAT(headers.out, Not(HasSubstr("program interpreter")));
    return;
  }
  EXPECT_THAT(front, HasSubstr("libstdc++"));
  // plinth-full needs them (so this test can tell the two apart) and the front none of them.
  for (const char* lib : {"libipopt", "libnlopt"}) {
    EXPECT_THAT(full, HasSubstr(lib));
    EXPECT_THAT(front, Not(HasSubstr(lib)));
  }
  for (const char* lib : {"blas", "lapack", "mumps", "scotch", "gfortran"}) EXPECT_THAT(front, Not(HasSubstr(lib)));
}

TEST(CliStartup, FrontAndFullGiveTheSameAnswers) {
  const std::string spec = quote((std::filesystem::path(PLINTH_SOURCE_DIR) / "examples/seed_sliding_cp1.json").string());
  const RunResult front = run_plinth("simulate " + spec);
  const RunResult full = run_shell(quote(kFull.string()) + " simulate " + spec);
  ASSERT_EQ(front.code, 0) << front.err;
  EXPECT_EQ(front.out, full.out);
  // An optimisation command through the front: plinth-full's own exit code and message.
  const RunResult missing = run_plinth("calibrate /nonexistent/spec.json");
  EXPECT_EQ(missing.code, 2);
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent/spec.json"));
  EXPECT_THAT(missing.err, Not(HasSubstr("cannot run")));
}

}  // namespace

// Units in CSV headers: sweep, fragility (runs and curves), recommend --out-csv and
// simulate --histories name their columns with units (max_abs_slide_m, motion.pga_mps2, t_s);
// sweep.outputs takes either spelling; a CSV written before the rename (outputs without units)
// resumes and merges to the rows of a fresh run, byte for byte, under the new header. The
// fragility CSV prints its levels as typed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "plinth/spec/sweep_units.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using namespace plinth::testing;

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// `text` with its first line replaced: what an earlier plinth wrote for the same rows.
std::string with_header(const std::string& text, const std::string& header) {
  return header + text.substr(text.find('\n'));
}

// The first `n` lines (header and n - 1 rows): an interrupted run's CSV.
std::string first_lines(const std::string& text, int n) {
  std::size_t at = 0;
  for (int i = 0; i < n; ++i) at = text.find('\n', at) + 1;
  return text.substr(0, at);
}

TEST(CsvUnits, OutputNamesMapBothWays) {
  using cli::output_column;
  using cli::output_key;
  EXPECT_EQ(output_column("max_abs_slide"), "max_abs_slide_m");
  EXPECT_EQ(output_column("time_in_mode.slide_rock"), "time_in_mode.slide_rock_s");
  EXPECT_EQ(output_column("energy.input"), "energy.input_j");
  EXPECT_EQ(output_column("peak_point_acceleration.top"), "peak_point_acceleration.top_mps2");
  EXPECT_EQ(output_column("motion.pga"), "motion.pga_mps2");
  EXPECT_EQ(output_column("motion.pgv"), "motion.pgv_mps");
  EXPECT_EQ(output_column("max_abs_theta"), "max_abs_theta_rad");
  // Ratios, counts, flags and names have no unit; pga_g has its own.
  for (const char* k : {"max_theta_over_alpha", "impacts", "overturned", "first_mode", "termination", "motion.pga_g"}) {
    EXPECT_EQ(output_column(k), k);
    EXPECT_EQ(output_key(k), k);
  }
  for (const char* k : {"max_abs_slide", "time_in_mode.rock", "energy.impact", "motion.pga", "motion.duration",
                        "peak_abs_acceleration", "max_abs_theta", "peak_point_acceleration.nose"}) {
    EXPECT_EQ(output_key(output_column(k)), k);
    EXPECT_EQ(output_key(k), k);
  }
  // A suffix that is not the key's unit is part of the name.
  EXPECT_EQ(output_key("max_abs_slide_s"), "max_abs_slide_s");
  EXPECT_EQ(output_key("surface.mu_s"), "surface.mu_s");
  // Parameter columns (spec paths) are left alone; outputs after "motion" get their units.
  EXPECT_EQ(cli::with_unit_columns({"point", "object.width", "motion_index", "motion", "max_abs_slide", "end_time_s"}),
            (std::vector<std::string>{"point", "object.width", "motion_index", "motion", "max_abs_slide_m", "end_time_s"}));
}

TEST(CsvUnits, SweepHeaderHasUnitsOutputsTakeEitherNameAndJsonKeepsTheKeys) {
  TempDir dir;
  json spec = json::parse(read_file(kSource / "examples" / "sweep_mu_gamma.json"));
  spec["sweep"]["outputs"] = {"first_mode", "max_abs_slide", "time_in_mode.rock", "motion.pga", "motion.pga_g", "end_time"};
  spec["sweep"]["plots"] = {{{"name", "slide"}, {"x", "surface.mu_s"}, {"y", "max_abs_slide"}, {"series", "object.width"}}};
  dir.write("old.json", spec.dump());
  spec["sweep"]["outputs"] = {"first_mode", "max_abs_slide_m", "time_in_mode.rock_s", "motion.pga_mps2", "motion.pga_g", "end_time_s"};
  spec["sweep"]["plots"][0]["y"] = "max_abs_slide_m";
  dir.write("new.json", spec.dump());
  for (const char* name : {"old", "new"}) {
    const std::string n = name;
    const RunResult r = run_plinth("sweep " + quote((dir.path / (n + ".json")).string()) + " --threads 1 --out-csv " +
                                   quote((dir.path / (n + ".csv")).string()) + " --out-json " +
                                   quote((dir.path / (n + "_rows.json")).string()) + " --plots " + quote((dir.path / n).string()));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string csv = read_file(dir.path / "old.csv");
  EXPECT_EQ(first_line(csv),
            "point,object.width,surface.mu_s,motion_index,motion,first_mode,max_abs_slide_m,time_in_mode.rock_s,"
            "motion.pga_mps2,motion.pga_g,end_time_s");
  EXPECT_EQ(read_file(dir.path / "new.csv"), csv);  // the same columns whichever name the spec used
  // The JSON names outputs by their summary keys, as simulate's JSON does.
  const json rows = json::parse(read_file(dir.path / "new_rows.json"));
  EXPECT_EQ(rows["sweep"]["outputs"], json({"first_mode", "max_abs_slide", "time_in_mode.rock", "motion.pga", "motion.pga_g", "end_time"}));
  EXPECT_TRUE(rows["rows"][0]["outputs"].contains("max_abs_slide"));
  EXPECT_EQ(json::parse(read_file(dir.path / "old_rows.json"))["rows"], rows["rows"]);
  // The plot found its column by either name and labels the axis with the unit.
  EXPECT_THAT(read_file(dir.path / "new" / "slide.svg"), HasSubstr("max_abs_slide_m (m)"));
}

// A CSV written before the rename: resumed, its rows are kept byte for byte and the file gets
// the new header, equal to an uninterrupted run; merged, old shards give the new header too.
TEST(CsvUnits, OldHeadersResumeAndMergeToTheFreshRun) {
  TempDir dir;
  const fs::path spec = kSource / "examples" / "sweep_mu_gamma.json";
  const std::string s = quote(spec.string());
  RunResult r = run_plinth("sweep " + s + " --threads 1 --out-csv " + quote((dir.path / "full.csv").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string full = read_file(dir.path / "full.csv");
  const std::string new_header = first_line(full);
  ASSERT_THAT(new_header, HasSubstr(",max_abs_slide_m,time_in_mode.rock_s,time_in_mode.slide_rock_s,"));
  std::string old_header = new_header;
  for (const char* unit : {"max_abs_slide_m", "time_in_mode.rock_s", "time_in_mode.slide_rock_s"}) {
    const std::string u = unit;
    old_header.replace(old_header.find(u), u.size(), u.substr(0, u.rfind('_')));
  }
  ASSERT_EQ(old_header.find("_m,"), std::string::npos) << old_header;
  // Interrupted after 10 rows, written by the earlier plinth (same sidecar: the spec is the same).
  const fs::path cut = dir.path / "cut.csv";
  write_file(cut, with_header(first_lines(full, 11), old_header));
  fs::copy_file(dir.path / "full.csv.meta.json", dir.path / "cut.csv.meta.json");
  r = run_plinth("sweep " + s + " --threads 1 --resume --out-csv " + quote(cut.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(cut), full);

  // Two shards written by the earlier plinth merge to the serial CSV under the new header.
  std::vector<std::string> shards;
  for (int i = 0; i < 2; ++i) {
    const fs::path p = dir.path / (std::to_string(i) + "_shard.csv");  // not "p" + ...: a false -Wrestrict in gcc 12
    r = run_plinth("sweep " + s + " --threads 1 --shard " + std::to_string(i) + "/2 --out-csv " + quote(p.string()));
    ASSERT_EQ(r.code, 0) << r.err;
    write_file(p, with_header(read_file(p), old_header));
    shards.push_back(quote(p.string()));
  }
  r = run_plinth("merge " + shards[0] + " " + shards[1] + " --out " + quote((dir.path / "m.csv").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(dir.path / "m.csv"), full);
  // One old, one new shard: the same table.
  write_file(dir.path / "1_shard.csv", with_header(read_file(dir.path / "1_shard.csv"), new_header));
  r = run_plinth("merge " + shards[0] + " " + shards[1] + " --out " + quote((dir.path / "m2.csv").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(dir.path / "m2.csv"), full);
  // A header that differs in more than units is still refused.
  write_file(cut, with_header(first_lines(full, 11), old_header + "x"));
  r = run_plinth("sweep " + s + " --threads 1 --resume --out-csv " + quote(cut.string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("its header differs"));
}

TEST(CsvUnits, FragilityRunsResumeFromAnOldHeaderAndTheCurveCsvHasLevelsAsTyped) {
  TempDir dir;
  json spec = json::parse(read_file(kSource / "examples" / "fragility_default.json"));
  spec["fragility"]["levels"] = {{"from", 0.1}, {"to", 0.5}, {"steps", 5}};  // 0.1 + 2 * 0.1 is 0.30000000000000004
  const fs::path f = dir.write("f.json", spec.dump());
  const fs::path runs = dir.path / "runs.csv", curves = dir.path / "curves.csv";
  RunResult r = run_plinth("fragility " + quote(f.string()) + " --threads 1 --runs-csv " + quote(runs.string()) +
                           " --out-csv " + quote(curves.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string full = read_file(runs);
  EXPECT_EQ(first_line(full), "point,level,motion_index,motion,scale,max_theta_over_alpha,max_abs_slide_m,"
                              "max_slide_right_m,max_slide_left_m,uplift,overturned");
  const std::string table = read_file(curves);
  EXPECT_THAT(first_line(table), StartsWith("level_g,records,uplift_exceed,uplift_fraction,"));
  std::vector<std::string> levels;
  for (std::size_t at = table.find('\n') + 1; at < table.size(); at = table.find('\n', at) + 1) {
    levels.push_back(table.substr(at, table.find(',', at) - at));
  }
  EXPECT_EQ(levels, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5"}));

  // The runs CSV of an earlier plinth (slides without "_m"), cut after 12 runs, resumes to the same file.
  const std::string old_header = "point,level,motion_index,motion,scale,max_theta_over_alpha,max_abs_slide,"
                                 "max_slide_right,max_slide_left,uplift,overturned";
  const fs::path cut = dir.path / "cut.csv";
  write_file(cut, with_header(first_lines(full, 13), old_header));
  fs::copy_file(dir.path / "runs.csv.meta.json", dir.path / "cut.csv.meta.json");
  r = run_plinth("fragility " + quote(f.string()) + " --threads 1 --resume --runs-csv " + quote(cut.string()) +
                 " --out-csv " + quote((dir.path / "curves2.csv").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(cut), full);
  EXPECT_EQ(read_file(dir.path / "curves2.csv"), table);
}

TEST(CsvUnits, HistoryColumnsCarryTheirUnits) {
  TempDir dir;
  const fs::path spec = dir.write("s.json", R"({
    "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12}, "surface": {"mu_s": 0.3},
    "motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 0.2},
    "options": {"histories": ["theta", "theta_dot", "x", "x_dot", "y", "y_dot", "mode", "normal_force",
                              "friction_force", "cg_acceleration", "ground_acceleration", "top_acceleration"],
                "after_motion": 0}})");
  const RunResult r = run_plinth("simulate " + quote(spec.string()) + " --histories " + quote((dir.path / "h.csv").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(first_line(read_file(dir.path / "h.csv")),
            "t_s,theta_rad,theta_dot_radps,x_m,x_dot_mps,y_m,y_dot_mps,mode,normal_force_n,friction_force_n,"
            "cg_acceleration_mps2,ground_acceleration_mps2,top_acceleration_mps2");
}

}  // namespace
}  // namespace plinth

// Golden trajectories: a fixed list of scenes that covers every mode, transition and body kind,
// with their summaries and event sequences stored as data in tests/solver/golden/trajectories.json.
// Any change to the solver shows here what it moved. A change that moves a scene on purpose
// regenerates the file in the same commit (PLINTH_UPDATE_GOLDEN=1 build/tests/test_solver
// --gtest_filter='Golden.*') and says why in the commit message.
//
// Tolerances: this machine kind and compiler give bit-identical results run to run, so the
// bars are round-off, not accuracy: summary numbers agree to 1e-9 relative (or 1e-12 absolute,
// for quantities that are zero up to round-off), event times to 1e-9 s, and counts, modes,
// event kinds and terminations exactly. A refactor that only regroups arithmetic moves chaotic
// rocking by more than round-off after many impacts, so the scenes are kept short (at most ~50
// impacts recorded in full); the test prints the largest deviation it saw, so a note can state
// "bit-identical" (0) rather than "within tolerance".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plinth/objects/generators.hpp"
#include "random_scenes.hpp"
#include "scenes.hpp"

namespace plinth {
namespace {

using nlohmann::ordered_json;
using testing::block;
using testing::Dice;
using testing::harmonic_motion;
using testing::kanai_tajimi_motion;
using testing::kG;
using testing::pulse_motion;
using testing::surface;

constexpr double kRelTol = 1e-9;
constexpr double kAbsTol = 1e-12;
constexpr double kTimeTol = 1e-9;
constexpr std::size_t kEventsStored = 60;  // the first events of a scene, in full

struct GoldenScene {
  std::string name;
  RigidBody body;
  Surface pad;
  GroundMotion motion;
  SimulationOptions options;
};


GroundMotion with_vertical_harmonic(GroundMotion m, double f_hz, double a_mps2) {
  const GroundMotion vertical = harmonic_motion(f_hz, a_mps2, m.end_time() + 1.0, 0.3, 0.0);
  return testing::with_vertical(std::move(m), vertical);
}

std::vector<GoldenScene> scenes() {
  std::vector<GoldenScene> s;
  auto add = [&](std::string name, RigidBody body, Surface pad, GroundMotion motion,
                 const std::function<void(SimulationOptions&)>& tweak = {}) {
    SimulationOptions o;
    o.record_events = true;
    o.after_motion_s = 3.0;
    if (tweak) tweak(o);
    s.push_back({std::move(name), body, pad, std::move(motion), o});
  };
  const RigidBody slender = block(0.1, 0.4), squat = block(0.3, 0.3), stocky = block(0.2, 0.4);
  // Rest and slide (closed forms).
  add("rest_weak_harmonic", slender, surface(0.5, 0.44), harmonic_motion(2.0, 0.1 * kG, 3.0, 0.0, 0.2));
  add("slide_squat_harmonic", squat, surface(0.2, 0.18), harmonic_motion(2.0, 0.4 * kG, 3.0, 0.0, 0.2));
  add("slide_with_vertical", squat, surface(0.2, 0.18),
      with_vertical_harmonic(harmonic_motion(3.0, 0.35 * kG, 2.0, 0.0, 0.2), 5.0, 0.3 * kG));
  add("slide_initial_velocity", squat, surface(0.3, 0.25), testing::still(1.0),
      [](SimulationOptions& o) { o.initial.x_dot = 0.4; });
  add("slide_mu_k_equals_mu_s", squat, surface(0.25, 0.25), harmonic_motion(1.5, 0.3 * kG, 2.0, 0.0, 0.0));
  // Rocking about sticking pivots, impacts, Zeno ends.
  add("free_rocking_zeno", slender, surface(0.8, 0.7), testing::still(0.5),
      [](SimulationOptions& o) { o.initial.theta = 0.1; });
  add("free_rocking_e0", stocky, surface(0.8, 0.7, 0.0), testing::still(0.5),
      [](SimulationOptions& o) { o.initial.theta = 0.2; });
  add("free_rocking_e1", slender, surface(0.8, 0.7, 1.0), testing::still(1.0),
      [](SimulationOptions& o) {
        o.initial.theta = 0.05;
        o.after_motion_s = 0.5;
      });
  add("rock_harmonic", slender, surface(0.7, 0.6), harmonic_motion(2.5, 0.35 * kG, 2.0, 0.0, 0.2));
  add("rock_harmonic_rtol6", slender, surface(0.7, 0.6), harmonic_motion(2.5, 0.35 * kG, 2.0, 0.0, 0.2),
      [](SimulationOptions& o) { o.rtol = 1e-6; });
  add("rock_linearized", slender, surface(0.7, 0.6), harmonic_motion(2.5, 0.35 * kG, 2.0, 0.0, 0.2),
      [](SimulationOptions& o) { o.rocking = RockingModel::Linearized; });
  add("rock_vertical", slender, surface(0.7, 0.6),
      with_vertical_harmonic(harmonic_motion(2.5, 0.33 * kG, 2.0, 0.0, 0.2), 4.0, 0.4 * kG));
  add("rock_points_and_first_uplift", slender, surface(0.7, 0.6), harmonic_motion(2.5, 0.35 * kG, 2.0, 0.0, 0.2),
      [](SimulationOptions& o) {
        o.points = {{"top", 0.0, 0.8}, {"corner", 0.1, 0.8}};
        o.stop_at_first_uplift = false;
      });
  add("stop_at_first_uplift", slender, surface(0.7, 0.6), harmonic_motion(2.5, 0.35 * kG, 2.0, 0.0, 0.2),
      [](SimulationOptions& o) { o.stop_at_first_uplift = true; });
  // Overturning.
  add("overturn_one_sine", slender, surface(0.7, 0.6), pulse_motion(0, 0.6 * kG, 1.0, 0.0));
  add("overturn_go_on", slender, surface(0.7, 0.6), pulse_motion(0, 0.6 * kG, 1.0, 0.0),
      [](SimulationOptions& o) {
        o.stop_on_overturn = false;
        o.overturn_angle_rad = 0.5;
      });
  add("no_overturn_ricker", slender, surface(0.7, 0.6), pulse_motion(4, 0.5 * kG, 2.0, 0.0));
  // Slide-rock, pivot slip and stick, flight.
  add("slide_rock_low_mu", slender, surface(0.27, 0.24), harmonic_motion(2.0, 0.4 * kG, 2.5, 0.0, 0.2));
  add("slide_rock_mu_k_above_b_over_h", slender, surface(0.3, 0.3), harmonic_motion(1.0, 0.45 * kG, 2.0, 0.0, 0.3));
  add("flight_strong_vertical", stocky, surface(0.6, 0.5),
      with_vertical_harmonic(harmonic_motion(3.0, 0.3 * kG, 1.5, 0.0, 0.0), 6.0, 1.3 * kG));
  add("flight_slender", slender, surface(0.6, 0.5),
      with_vertical_harmonic(harmonic_motion(2.0, 0.5 * kG, 1.5, 0.0, 0.0), 5.0, 1.2 * kG));
  // Off-centre bodies (the impacts issue's repros) and the double threshold mu_s = b/h.
  add("off_centre_harmonic_mu030", testing::off_centre_body(), surface(0.30, 0.30), harmonic_motion(2.0, 0.5 * kG, 3.0, 0.0, 0.5));
  add("off_centre_harmonic_mu028", testing::off_centre_body(), surface(0.28, 0.28), harmonic_motion(2.0, 0.5 * kG, 3.0, 0.0, 0.5));
  add("off_centre_free_mu028", testing::off_centre_body(), surface(0.28, 0.28), testing::still(1.0),
      [](SimulationOptions& o) {
        o.initial.theta = 0.01;
        o.rtol = 1e-6;
        o.max_events = 2000;
      });
  add("off_centre_free_mu050", testing::off_centre_body(), surface(0.5, 0.45), testing::still(1.0),
      [](SimulationOptions& o) { o.initial.theta = -0.02; });
  add("double_threshold_mu_b_over_h", block(0.2, 0.5), surface(0.4, 0.352),
      harmonic_motion(2.0, 0.6 * kG, 1.0, 0.0, 0.0), [](SimulationOptions& o) { o.max_events = 3000; });
  add("low_user_e_slips", block(0.15, 0.5), surface(0.5, 0.5, 0.6), testing::still(0.5),
      [](SimulationOptions& o) { o.initial.theta = 0.1; });
  // Noise records.
  for (std::uint64_t seed : {3u, 7u})
    add("kanai_tajimi_seed" + std::to_string(seed), slender, surface(0.6, 0.53),
        kanai_tajimi_motion(15.0, 0.6, 0.4 * kG, 3.0, 0.01, seed));
  // A few scenes of the property tests' generator (blocks and off-centre bodies, any e).
  Dice dice(0x676f6c64);  // "gold"
  for (int i = 0; i < 8; ++i) {
    testing::Scene r = testing::random_scene(dice, {false, 2.0});
    add("random_" + std::to_string(i), r.body, r.surface, std::move(r.motion),
        [](SimulationOptions& o) { o.max_events = 5000; });
  }
  return s;
}

ordered_json mode_times(const ModeTimes& t) {
  return {{"rest", t.rest}, {"slide", t.slide}, {"rock", t.rock}, {"slide_rock", t.slide_rock}, {"flight", t.flight}};
}

ordered_json summary_of(const SimulationResult& r) {
  ordered_json j;
  j["termination"] = to_string(r.termination);
  j["max_abs_theta"] = r.max_abs_theta;
  j["max_theta_over_alpha"] = r.max_theta_over_alpha;
  j["overturned"] = r.overturned;
  j["overturn_time_s"] = std::isnan(r.overturn_time_s) ? -1.0 : r.overturn_time_s;
  j["max_slide_right"] = r.max_slide_right;
  j["max_slide_left"] = r.max_slide_left;
  j["residual_slide"] = r.residual_slide;
  j["slide_path"] = r.slide_path;
  j["impacts"] = r.impacts;
  j["time_in_mode"] = mode_times(r.time_in_mode);
  j["first_mode"] = to_string(r.first_mode);
  j["first_slip_time_s"] = std::isnan(r.first_slip_time_s) ? -1.0 : r.first_slip_time_s;
  j["first_uplift_time_s"] = std::isnan(r.first_uplift_time_s) ? -1.0 : r.first_uplift_time_s;
  j["peak_abs_acceleration_mps2"] = r.peak_abs_acceleration_mps2;
  j["peak_point_acceleration_mps2"] = r.peak_point_acceleration_mps2;
  j["energy"] = {{"input", r.energy.input_j},   {"friction", r.energy.friction_j}, {"impact", r.energy.impact_j},
                 {"final", r.energy.final_j},   {"initial", r.energy.initial_j}};
  j["end_time_s"] = r.end_time_s;
  j["final_mode"] = to_string(r.final_mode);
  j["final_theta"] = r.final_state.theta;
  j["final_x"] = r.final_state.x;
  j["events"] = r.events.size();
  ordered_json events = ordered_json::array();
  for (std::size_t i = 0; i < r.events.size() && i < kEventsStored; ++i) {
    const Event& e = r.events[i];
    events.push_back({e.time_s, std::string(to_string(e.kind)) + ":" + to_string(e.before) + ">" + to_string(e.after) +
                                    (e.pivot_after == Corner::Right ? ":R" : ":L")});
  }
  j["first_events"] = events;
  return j;
}

std::string golden_path() { return std::string(PLINTH_SOURCE_DIR) + "/tests/solver/golden/trajectories.json"; }

// Compares two JSON values of the same shape, numbers to the tolerances above (times to
// kTimeTol); appends the differences to `out` and keeps the largest deviation as a fraction of
// its tolerance in `worst`.
void compare(const ordered_json& want, const ordered_json& got, const std::string& path, bool is_time,
             double& worst, std::vector<std::string>& out) {
  if (want.is_number() && got.is_number() && (want.is_number_float() || got.is_number_float())) {
    const double a = want.get<double>(), b = got.get<double>();
    const double fraction = std::abs(a - b) / (is_time ? kTimeTol : std::max(kAbsTol, kRelTol * std::abs(a)));
    worst = std::max(worst, fraction);
    if (!(fraction <= 1.0)) {
      std::ostringstream os;
      os << std::setprecision(17) << path << ": stored " << a << ", now " << b;
      out.push_back(os.str());
    }
    return;
  }
  if (want.is_array() && got.is_array()) {
    if (want.size() != got.size())
      out.push_back(path + ": stored " + std::to_string(want.size()) + " entries, now " + std::to_string(got.size()));
    for (std::size_t i = 0; i < std::min(want.size(), got.size()); ++i)
      compare(want[i], got[i], path + "[" + std::to_string(i) + "]", is_time, worst, out);
    return;
  }
  if (want.is_object() && got.is_object()) {
    for (const auto& [key, value] : want.items()) {
      if (!got.contains(key)) {
        out.push_back(path + "." + key + ": missing now");
        continue;
      }
      compare(value, got[key], path + "." + key, false, worst, out);
    }
    return;
  }
  if (want != got) out.push_back(path + ": stored " + want.dump() + ", now " + got.dump());
}

// Splits [[time, label], ...] into the labels (compared exactly) and the times.
std::pair<ordered_json, ordered_json> split_events(ordered_json summary) {
  ordered_json times = ordered_json::array(), labels = ordered_json::array();
  for (const auto& e : summary["first_events"]) {
    times.push_back(e[0]);
    labels.push_back(e[1]);
  }
  summary["first_events"] = labels;
  return {summary, times};
}

TEST(Golden, TrajectoriesMatchTheStoredOnes) {
  ordered_json now = ordered_json::object();
  for (const GoldenScene& s : scenes()) {
    now[s.name] = summary_of(simulate(s.body, s.pad, s.motion, s.options));
  }
  if (const char* update = std::getenv("PLINTH_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    std::ofstream out(golden_path());
    out << std::setprecision(17) << now.dump(1) << "\n";
    GTEST_SKIP() << "wrote " << golden_path();
  }
  std::ifstream in(golden_path());
  ASSERT_TRUE(in) << "missing " << golden_path();
  const ordered_json stored = ordered_json::parse(in);
  double worst = 0.0;
  std::vector<std::string> diffs;
  for (const auto& [name, want] : stored.items()) {
    if (!now.contains(name)) {
      diffs.push_back(name + ": scene no longer defined");
      continue;
    }
    const auto [w, w_times] = split_events(want);
    const auto [g, g_times] = split_events(now[name]);
    compare(w, g, name, false, worst, diffs);
    compare(w_times, g_times, name + ".event_times", true, worst, diffs);
  }
  for (const auto& [name, value] : now.items())
    if (!stored.contains(name)) diffs.push_back(name + ": new scene, not stored (regenerate the file)");
  std::ostringstream all;
  for (const std::string& d : diffs) all << "  " << d << "\n";
  EXPECT_TRUE(diffs.empty()) << diffs.size() << " differences from " << golden_path() << ":\n" << all.str();
  std::printf("[golden] %zu scenes; largest deviation %.3g of its tolerance\n", now.size(), worst);
}

}  // namespace
}  // namespace plinth

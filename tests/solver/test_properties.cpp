// Randomised property tests over thousands of scenes from a fixed seed
// (random_scenes.hpp): every run ends cleanly with finite results, its energy report closes,
// mirroring the ground motion mirrors the response, and the mass does not change the motion.
// A failure tallies the kinds of failure and prints the first scenes as the code that rebuilds
// them. Scenes the solver failed are pinned one by one at the end of the file
// (PropertyRegressions once fixed, SolverFindings while open). Runs are bounded in time by a
// watchdog, so a hang is reported as a failure of its scene instead of stalling the binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "random_scenes.hpp"
#include "scenes.hpp"

namespace plinth {
namespace {

using testing::Scene;

constexpr std::uint64_t kSeed = 0x706c696e7468;  // "plinth"

// Scene counts. A scene costs ~20 us median and ~2 ms on average in Release, watchdog thread
// included (long rocking sequences with e = 1 take ~0.1 s; a run to the event cap, when a solver
// bug causes one, ~0.3 s), so the file runs in ~12 s; under ASan+UBSan (10-20x slower) a fifth
// of the scenes keep each test to seconds.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif
constexpr int kCountDivisor = kSanitized ? 5 : 1;
constexpr int kScenes = 3000 / kCountDivisor;
constexpr int kMirrorScenes = 1500 / kCountDivisor;
constexpr int kMassScenes = 1000 / kCountDivisor;

// A run longer than this is a hang: the slowest scene takes ~0.13 s in Release, ~2 s sanitized.
constexpr std::chrono::milliseconds kHangLimit{kSanitized ? 15000 : 3000};
// A loop stops at its first hang: the hung run's thread keeps spinning until the process ends
// and would slow every later scene (the failure is already reported).
constexpr int kMaxHangs = 1;
constexpr std::size_t kShownFailures = 8;  // failures printed in full; the rest are counted

// Collects failed scenes; the test fails once at the end with a tally by kind of failure and the
// first few scenes in full.
class Failures {
 public:
  void add(int index, const Scene& s, const std::string& kinds, const std::string& what) {
    ++count_;
    std::size_t start = 0;
    while (start < kinds.size()) {
      const std::size_t end = std::min(kinds.find(';', start), kinds.size());
      ++by_kind_[kinds.substr(start, end - start)];
      start = end + 1;
    }
    if (shown_.size() < kShownFailures)
      shown_.push_back("scene " + std::to_string(index) + ": " + what + "\n    " + s.description);
  }
  int count() const { return count_; }
  std::string report(int scenes, int planned) const {
    std::string out = std::to_string(count_) + " of " + std::to_string(scenes) + " scenes failed";
    if (scenes < planned) out += " (stopped at a hang; " + std::to_string(planned) + " planned)";
    out += ":";
    for (const auto& [kind, n] : by_kind_) out += "\n  " + std::to_string(n) + " x " + kind;
    out += "\nfirst failures:";
    for (const auto& s : shown_) out += "\n  " + s;
    return out;
  }

 private:
  int count_ = 0;
  std::map<std::string, int> by_kind_;
  std::vector<std::string> shown_;
};

// Gathers the properties that fail in one run: a short kind for the tally, and details.
struct Problems {
  std::string kinds, details;
  void require(bool ok, const std::string& kind, const std::string& detail) {
    if (ok) return;
    kinds += (kinds.empty() ? "" : ";") + kind;
    details += (details.empty() ? "" : "; ") + detail;
  }
  bool empty() const { return kinds.empty(); }
};

std::string num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

double energy_scale(const Scene& s, const SimulationResult& r) { return testing::energy_scale(s.body, s.motion, r); }
double energy_tolerance(const Scene& s, const SimulationResult& r, double rtol) {
  return testing::energy_tolerance(s.body, s.motion, r, rtol);
}

// "numerical_failure: no progress ... at t = 0.37 s" -> the message without the time, as a kind.
std::string termination_kind(const SimulationResult& r) {
  std::string message = r.message;
  if (const auto at = message.find(" at t = "); at != std::string::npos) message.resize(at);
  return std::string(to_string(r.termination)) + ": " + message;
}

// Every property of a single run.
Problems check_run(const Scene& s, const SimulationResult& r, double rtol) {
  Problems p;
  const bool clean = r.termination == Termination::EndOfMotion || r.termination == Termination::Overturned;
  p.require(clean, termination_kind(r), std::string("termination ") + to_string(r.termination) + " (" + r.message + ")");
  const ModeTimes& m = r.time_in_mode;
  const EnergyReport& e = r.energy;
  const State& f = r.final_state;
  const double finite_fields[] = {r.max_abs_theta, r.max_theta_over_alpha, r.max_abs_slide, r.residual_slide,
                                  r.slide_path, m.rest, m.slide, m.rock, m.slide_rock, m.flight,
                                  r.peak_abs_acceleration_mps2, e.input_j, e.friction_j, e.impact_j, e.final_j,
                                  e.initial_j, e.balance_error_j, r.end_time_s, f.x, f.x_dot, f.theta, f.theta_dot,
                                  f.y, f.y_dot};
  p.require(std::all_of(std::begin(finite_fields), std::end(finite_fields), [](double v) { return std::isfinite(v); }),
            "NaN or inf in the summary", "a summary field is not finite");
  // NaN only where it means "never happened".
  p.require(r.overturned == !std::isnan(r.overturn_time_s), "overturn time", "overturn_time_s disagrees with overturned");
  p.require(r.overturned == (r.termination == Termination::Overturned), "overturn flag",
            "overturned disagrees with the termination");
  if (std::isnan(r.first_uplift_time_s))
    p.require(m.rock == 0.0 && m.slide_rock == 0.0 && m.flight == 0.0 && r.impacts == 0 && r.max_abs_theta == 0.0,
              "rotation without uplift", "it never uplifted but rotated");
  if (std::isnan(r.first_slip_time_s))
    p.require(m.slide == 0.0 && m.slide_rock == 0.0, "slip without first slip", "it never slipped but spent time slipping");
  p.require(e.friction_j >= 0.0 && e.impact_j >= -1e-12 * energy_scale(s, r), "negative dissipation",
            "friction " + num(e.friction_j) + " J, impacts " + num(e.impact_j) + " J");
  p.require(e.max_impact_gain_j <= 1e-12 * energy_scale(s, r), "impact added energy",
            "an impact added " + num(e.max_impact_gain_j) + " J");
  // Every instant of the run is spent in exactly one mode.
  const double total = m.rest + m.slide + m.rock + m.slide_rock + m.flight;
  const double span = r.end_time_s - s.motion.start_time();
  p.require(std::abs(total - span) <= 1e-9 * std::max(1.0, span), "time in modes != run time",
            "time in the modes sums to " + num(total) + " s over a run of " + num(span) + " s");
  // Energy balance, initial + input = final + friction + impacts; a failed run's report is partial.
  if (clean) {
    const double tol = energy_tolerance(s, r, rtol);
    p.require(std::abs(e.balance_error_j) <= tol, "energy balance",
              "energy balance error " + num(e.balance_error_j) + " J exceeds " + num(tol) + " J (scale " +
                  num(energy_scale(s, r)) + " J, " + std::to_string(r.tolerances.steps) + " steps, " +
                  std::to_string(r.impacts) + " impacts)");
  }
  return p;
}

TEST(RandomScenes, FiniteCleanlyTerminatedAndEnergyBalanced) {
  testing::Dice dice(kSeed);
  const SimulationOptions options;  // defaults: rtol 1e-8, the event cap 200000
  Failures failures;
  int hangs = 0, overturned = 0, rocked = 0, slid = 0, scenes = 0;
  for (int i = 0; i < kScenes && hangs < kMaxHangs; ++i, ++scenes) {
    const Scene s = testing::random_scene(dice);
    const auto r = testing::simulate_within(s, options, kHangLimit);
    if (!r) {
      ++hangs;
      failures.add(i, s, "hang", "still running after " + std::to_string(kHangLimit.count()) + " ms (a hang)");
      continue;
    }
    const Problems p = check_run(s, *r, options.rtol);
    if (!p.empty()) failures.add(i, s, p.kinds, p.details);
    overturned += r->overturned;
    rocked += r->impacts > 0;
    slid += r->max_abs_slide > 0.0;
  }
  EXPECT_EQ(failures.count(), 0) << failures.report(scenes, kScenes);
  // The scenes must reach every regime, or the properties above prove little.
  EXPECT_GT(overturned, scenes / 20);
  EXPECT_GT(rocked, scenes / 10);
  EXPECT_GT(slid, scenes / 4);
}

// The linearised model (K2) books its energy with its own potential and work rate while it
// rocks, so its report closes as the nonlinear one does (it used to miss by up to 187 % of the
// energy scale, from the true potential and the true lever of a_h).
TEST(RandomScenes, LinearisedModelBalancesItsEnergy) {
  testing::Dice dice(kSeed + 1);
  SimulationOptions options;
  options.rocking = RockingModel::Linearized;
  Failures failures;
  int hangs = 0, rocked = 0, scenes = 0;
  for (int i = 0; i < kMassScenes && hangs < kMaxHangs; ++i, ++scenes) {
    const Scene s = testing::random_scene(dice);
    const auto r = testing::simulate_within(s, options, kHangLimit);
    if (!r) {
      ++hangs;
      failures.add(i, s, "hang", "still running after " + std::to_string(kHangLimit.count()) + " ms (a hang)");
      continue;
    }
    const Problems p = check_run(s, *r, options.rtol);
    if (!p.empty()) failures.add(i, s, p.kinds, p.details);
    rocked += r->impacts > 0;
  }
  EXPECT_EQ(failures.count(), 0) << failures.report(scenes, kMassScenes);
  EXPECT_GT(rocked, scenes / 10);
}

// Relative difference with an absolute floor (for quantities that are zero up to rounding).
bool close(double a, double b, double rel, double abs_floor) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + abs_floor;
}

TEST(RandomScenes, MirroredMotionMirrorsTheResponse) {
  // A uniform block is symmetric about its axis, so a_h -> -a_h must give theta -> -theta and
  // x -> -x: the same |theta|, impacts and time in each mode, the opposite residual slide.
  // The mirrored run performs the same arithmetic on negated numbers, so at most rounding may
  // separate them (1e-9 relative; they agree bit for bit today).
  testing::Dice dice(kSeed + 1);
  Failures failures;
  int hangs = 0, scenes = 0;
  for (int i = 0; i < kMirrorScenes && hangs < kMaxHangs; ++i, ++scenes) {
    const Scene s = testing::random_scene(dice, {.blocks_only = true});
    Scene mirror = s;
    mirror.motion = testing::mirrored(s.motion);
    const auto a = testing::simulate_within(s, {}, kHangLimit);
    const auto b = a ? testing::simulate_within(mirror, {}, kHangLimit) : std::nullopt;
    if (!a || !b) {
      ++hangs;
      failures.add(i, s, "hang", std::string("the ") + (a ? "mirrored" : "original") + " run hangs");
      continue;
    }
    const double rel = 1e-9;
    const double len = 1e-12 * corner_radius(s.body, Corner::Right);  // rounding floor, m
    const double t = 1e-12 * std::max(1.0, a->end_time_s);
    const ModeTimes &ma = a->time_in_mode, &mb = b->time_in_mode;
    Problems p;
    p.require(a->termination == b->termination, "termination", "terminations differ");
    p.require(a->overturned == b->overturned, "overturned", "overturned differs");
    p.require(a->impacts == b->impacts, "impacts",
              "impacts " + std::to_string(a->impacts) + " vs " + std::to_string(b->impacts));
    p.require(a->first_mode == b->first_mode, "first mode", "first mode differs");
    p.require(close(a->max_abs_theta, b->max_abs_theta, rel, 1e-15), "max |theta|",
              "max |theta| " + num(a->max_abs_theta) + " vs " + num(b->max_abs_theta));
    p.require(close(a->residual_slide, -b->residual_slide, rel, len), "residual slide",
              "residual slide " + num(a->residual_slide) + " vs mirrored " + num(b->residual_slide));
    p.require(close(a->final_state.theta, -b->final_state.theta, rel, 1e-15), "final theta", "final theta not mirrored");
    p.require(close(a->max_abs_slide, b->max_abs_slide, rel, len), "max |slide|", "max |slide| differs");
    p.require(close(ma.rest, mb.rest, rel, t) && close(ma.slide, mb.slide, rel, t) && close(ma.rock, mb.rock, rel, t) &&
                  close(ma.slide_rock, mb.slide_rock, rel, t) && close(ma.flight, mb.flight, rel, t),
              "time in mode", "time in mode differs");
    if (!p.empty()) failures.add(i, s, p.kinds, p.details);
  }
  EXPECT_EQ(failures.count(), 0) << failures.report(scenes, kMirrorScenes);
}

// The run of a scene with every mass (m and I_G) multiplied by k, against the original.
Problems compare_mass_scaled(const SimulationResult& a, const SimulationResult& b, double k) {
  Problems p;
  const ModeTimes &ma = a.time_in_mode, &mb = b.time_in_mode;
  p.require(a.termination == b.termination, "termination", "terminations differ");
  p.require(a.impacts == b.impacts, "impacts", "impacts " + std::to_string(a.impacts) + " vs " + std::to_string(b.impacts));
  p.require(a.max_abs_theta == b.max_abs_theta, "max |theta|",
            "max |theta| " + num(a.max_abs_theta) + " vs " + num(b.max_abs_theta));
  p.require(a.residual_slide == b.residual_slide && a.max_abs_slide == b.max_abs_slide && a.slide_path == b.slide_path,
            "slide", "residual slide " + num(a.residual_slide) + " vs " + num(b.residual_slide));
  p.require(a.end_time_s == b.end_time_s, "end time", "end time " + num(a.end_time_s) + " vs " + num(b.end_time_s));
  p.require(ma.rest == mb.rest && ma.slide == mb.slide && ma.rock == mb.rock && ma.slide_rock == mb.slide_rock &&
                ma.flight == mb.flight,
            "time in mode", "time in mode differs");
  p.require(a.final_state.theta == b.final_state.theta && a.final_state.x == b.final_state.x, "final state",
            "final state differs");
  p.require(a.peak_abs_acceleration_mps2 == b.peak_abs_acceleration_mps2, "peak acceleration",
            "peak acceleration differs");
  const EnergyReport &ea = a.energy, &eb = b.energy;
  p.require(k * ea.input_j == eb.input_j && k * ea.friction_j == eb.friction_j && k * ea.impact_j == eb.impact_j &&
                k * ea.final_j == eb.final_j && k * ea.initial_j == eb.initial_j,
            "energies", "energies do not scale with the mass: input " + num(ea.input_j) + " -> " + num(eb.input_j));
  return p;
}

TEST(RandomScenes, MassChangesNoKinematicsAndScalesTheEnergies) {
  // m enters the equations of motion only through ratios (m R / I_O, forces per unit mass), so
  // scaling m and I_G by k leaves every kinematic output unchanged and multiplies the energies by
  // k. With k a power of two every product with the mass is exact in floating point, so the runs
  // must agree bit for bit; any difference is a mass-dependent threshold or tolerance in the
  // solver. (A factor like 3.7 changes the rounding, and rocking with e near 1 is chaotic: it
  // amplifies a 1e-16 difference to a visible one, which says nothing about the mass.)
  testing::Dice dice(kSeed + 2);
  Failures failures;
  int hangs = 0, scenes = 0;
  for (int i = 0; i < kMassScenes && hangs < kMaxHangs; ++i, ++scenes) {
    const Scene s = testing::random_scene(dice);
    const double k = i % 2 == 0 ? 8.0 : 1.0 / 16.0;
    Scene scaled_scene = s;
    scaled_scene.body.mass_kg *= k;
    scaled_scene.body.inertia_cg_kgm2 *= k;
    const auto a = testing::simulate_within(s, {}, kHangLimit);
    const auto b = a ? testing::simulate_within(scaled_scene, {}, kHangLimit) : std::nullopt;
    if (!a || !b) {
      ++hangs;
      failures.add(i, s, "hang", std::string("the ") + (a ? "scaled" : "original") + " run hangs");
      continue;
    }
    const Problems p = compare_mass_scaled(*a, *b, k);
    if (!p.empty()) failures.add(i, s, p.kinds, "mass x" + num(k) + ": " + p.details);
  }
  EXPECT_EQ(failures.count(), 0) << failures.report(scenes, kMassScenes);
}

// --- Pinned scenes --------------------------------------------------------------------------
// Scenes on which the solver failed a property above, pinned one per kind of failure so that each
// can be run and debugged alone (a failed random scene's description is the code that rebuilds
// it; scene numbers are those of RandomScenes.FiniteCleanlyTerminatedAndEnergyBalanced). They
// state the same properties as the random tests. Each failed on an earlier solver during this
// work and passes now (PropertyRegressions); a scene that fails today goes in SolverFindings.

Scene pinned(RigidBody body, Surface surface, GroundMotion motion, const char* what) {
  Scene s;
  s.symmetric = body.half_width_left_m == body.half_width_right_m;
  s.body = body;
  s.surface = surface;
  s.motion = std::move(motion);
  s.description = what;
  return s;
}

void expect_properties_hold(const Scene& s) {
  const SimulationOptions options;
  const auto r = testing::simulate_within(s, options, kHangLimit);
  ASSERT_TRUE(r.has_value()) << "still running after " << kHangLimit.count() << " ms (a hang): " << s.description;
  const Problems p = check_run(s, *r, options.rtol);
  EXPECT_TRUE(p.empty()) << p.details << "\n  " << s.description;
}

using testing::harmonic_motion;
using testing::kanai_tajimi_motion;
using testing::pulse_motion;
using testing::with_vertical;

// An off-centre body: I_O about the right corner (b_r = 0.2 m) exceeds I_O about the left one.
const RigidBody kOffCentre{0.1, 0.2, 0.5, 10.0, 10.0 * 0.1 * 0.1, 1.0};

TEST(PropertyRegressions, ZenoTailWithAGivenRestitutionOfOne) {
  // Once a given e = 1 was capped per impact at the energy-conserving ratio, rocking of an
  // off-centre body decayed (by e_LR^2 each cycle) and its impacts accumulated in finite time, but
  // the Zeno tail was only summed when both ratios were below 1: the run ground through impacts
  // of vanishing size to the event cap (199999 impacts by t = 12.9 s, 1e-16 J left) instead of
  // resting at the accumulation time. 31 random scenes (off-centre bodies, e = 1 given) ended at
  // the event cap so, scene 230 already at t = 0.41 s of shaking.
  SimulationOptions o;
  o.initial.theta = -0.5 * corner_alpha(kOffCentre, Corner::Left);
  o.after_motion_s = 0.0;
  const SimulationResult r = simulate(kOffCentre, {1.0, 1.0, 1.0}, testing::still(20.0), o);
  EXPECT_EQ(r.termination, Termination::EndOfMotion) << r.message;
  EXPECT_EQ(r.final_mode, Mode::Rest);
  EXPECT_LT(r.impacts, 10000);
  expect_properties_hold(pinned(
      RigidBody{0.6214253034572832, 0.67440571651839409, 0.47118225661768587, 223.85198738058696, 51.495151636324607,
                0.57139804365669611},
      {1.4072055410254176, std::nullopt, 1},
      scaled(kanai_tajimi_motion(21.430232940865423, 0.74696922317356063, 14.05781520145756, 2.0291800906320954, 0.01,
                                 95435),
             -1.527084312720111),
      "scene 230: off-centre body, mu_s 1.41, e 1, Kanai-Tajimi 2.2 g"));
}

TEST(PropertyRegressions, NoProgressAtOneInstantWithAGivenRestitutionOfOne) {
  // Scene 657 ended in NumericalFailure "no progress: more than 1000 mode changes at one instant"
  // (6 of the random scenes, all off-centre bodies with e = 1 given, after the e cap).
  expect_properties_hold(pinned(
      RigidBody{0.030439297220795376, 0.024208781092655059, 0.12739736565815316, 17.86254787963988,
                0.047304907402313676, 0.2954306261581382},
      {0.23338601685285032, 0.13817912872111907, 1},
      scaled(harmonic_motion(7.1550645907160728, 2.8279048574014363, 3.9952122360769184, 0, 0), -1.5787036751443972),
      "scene 657: off-centre body, mu_s 0.23, mu_k 0.14, e 1, harmonic 7.2 Hz 0.46 g"));
}

TEST(PropertyRegressions, SlidingIntoFlightTerminates) {
  // Scene 419 hung (no events, no progress): a vertical motion beyond 1 g lifted a sliding block
  // off while the slide fast path kept re-entering slide at g + a_v ~ 0.
  expect_properties_hold(pinned(
      make_body({0.27026328481583956, 0.35109955362676842, 38.349622602299029}),
      {0.54924531848638558, 0.32718986663326655, 0},
      with_vertical(scaled(kanai_tajimi_motion(11.846793869136107, 0.59878129990481466, 11.414165340638622,
                                               5.1965057461894979, 0.005, 60139),
                           -1.3022534300907473),
                    harmonic_motion(5.9679597869814272, 10.009590948930201, 1.4979971307778941, 0, 0.2)),
      "scene 419: block, mu_s 0.55, mu_k 0.33, e 0, Kanai-Tajimi 2.3 g with a 1.02 g vertical harmonic"));
}

TEST(PropertyRegressions, StickSlipAtMuKEqualsMuS) {
  // The commonest failure (~2 % of the scenes, most with mu_k = mu_s) was NumericalFailure "no
  // progress: more than 1000 mode changes at one instant", slip -> stick -> slip where a slip in
  // the -x direction starts. Smallest case: Newmark's squat block (b/h = 2, cannot rock),
  // mu_s = mu_k = 0.3 under 0.5 g at 1 Hz: the first slip (+x, t = 0.10 s) was fine, the second
  // (-x, t = 0.60 s) chattered, at every sample step from 1e-4 to 0.05 s.
  const GroundMotion m =
      testing::sampled([](double t) { return 0.5 * testing::kG * std::sin(2 * std::numbers::pi * t); }, 4.0, 1e-3);
  expect_properties_hold(pinned(testing::block(0.4, 0.2, 10.0), {0.3, 0.3, std::nullopt}, m,
                                "Newmark block b = 0.4, h = 0.2, mu_s = mu_k = 0.3, a = 0.5 g sin(2 pi t), dt 1 ms"));
  expect_properties_hold(pinned(
      make_body({0.039760644997857968, 0.15188689980833953, 642.19944103341606}),
      {0.19325777269347635, 0.19325777269347635, 0.52135851276174272},
      with_vertical(scaled(kanai_tajimi_motion(23.913001272509767, 0.57691200618480143, 13.807934612246767,
                                               3.2654445359647974, 0.01, 34297),
                           1.3596903133515463),
                    kanai_tajimi_motion(11.339424692014104, 0.535255846470027, 2.1118633867285324,
                                        4.2225174460845336, 0.01, 39973)),
      "scene 12: slender block b/h 0.26, mu_s = mu_k 0.19, e 0.52, Kanai-Tajimi 1.9 g + 0.2 g vertical"));
}

TEST(PropertyRegressions, PainleveIndeterminatePivot) {
  // Scene 335 ended in NumericalFailure "contact at the pivot is inconsistent: it can neither
  // stick nor slip (Painleve)" under a rectangular pulse.
  expect_properties_hold(pinned(
      RigidBody{0.11304743988660863, 0.098841818578446011, 0.19027860169209257, 41.076565327596676,
                0.084573664089639927, 0.41765607483466483},
      {1.1116962622193316, std::nullopt, 1},
      scaled(pulse_motion(3, 12.554208055113472, 4.126491806990086, 5.0965771777515672), 1.7751477233450621),
      "scene 335: off-centre body, mu_s 1.11, e 1, rectangular pulse 2.3 g"));
}

TEST(PropertyRegressions, SlideRockAtHighFriction) {
  // Scene 988 ended in NumericalFailure "slide-rock contact problem has no solution (Painleve
  // paradox: mu_k too large)" for mu_k = 1.27 under a one-sine pulse.
  expect_properties_hold(pinned(
      RigidBody{0.053717832680986635, 0.033840679594407737, 0.069128678606535598, 0.84341481653151429,
                0.00129155916977368, 0.13759558577142081},
      {1.2720944585322873, 1.2720944585322873, 1},
      scaled(pulse_motion(0, 13.914475201738908, 4.6233493069202494, 0), 1.7363643405335565),
      "scene 988: off-centre body, mu_s = mu_k 1.27, e 1, one-sine pulse 2.5 g"));
}

TEST(PropertyRegressions, EnergyBalanceOfSlideRock) {
  // Scene 1534: the balance error was ~2e-4 of the energy scale at rtol 1e-6 and 1e-8 alike (and
  // 1e-5 at rtol 1e-12): friction_j in slide-rock changed by 1e-3 relative between rtol 1e-8 and
  // 1e-12 while the kinematics agreed to 1e-7.
  expect_properties_hold(pinned(
      make_body({1.5931294023962084, 2.2120908547454303, 14.312968111579}),
      {1.3169815726415901, 1.2222102788335065, 0.6933489699090627},
      with_vertical(scaled(harmonic_motion(7.0198987061573552, 14.199507262193123, 1.2760844665105124, 0, 0),
                           1.3263733838001917),
                    pulse_motion(0, -0.40840860141729818, 4.1306896498583647, 0)),
      "scene 1534: block b/h 0.72, mu_s 1.32, mu_k 1.22, e 0.69, harmonic 7 Hz 1.9 g"));
}

TEST(PropertyRegressions, ImpactDuringSlideRockDissipates) {
  // Scene 981: a slender block with e = 0 gained 1e-3 J at its single impact (impact_j < 0): the
  // slip velocity of the old pivot was handed to the new contact unchanged.
  expect_properties_hold(pinned(
      make_body({0.075022889721311617, 0.6032083359393251, 599.47021874291363}),
      {0.13430431098751877, 0.068922324625907708, 0},
      scaled(harmonic_motion(7.6725258059786432, 11.254273569590671, 1.0896177642727716, 4.7857249511881417, 0.2),
             -1.2739017821390253),
      "scene 981: block b/h 0.12, mu_s 0.13, mu_k 0.07, e 0, harmonic 7.7 Hz 1.5 g"));
  // Scene 1432: the same with Housner's e on an off-centre body (-0.039 J over 17 impacts).
  expect_properties_hold(pinned(
      RigidBody{0.18886448130591488, 0.44536060957189372, 0.5334572889798288, 13.379448312209572,
                0.40030325620900192, 0.77239228027247653},
      {0.39036904732739586, std::nullopt, std::nullopt},
      scaled(harmonic_motion(7.0989214801585092, 6.3210742983745218, 3.7334364677918406, 0.54302428556350157, 0),
             -1.8580819805420004),
      "scene 1432: off-centre body, mu_s 0.39, default mu_k, Housner e, harmonic 7.1 Hz 1.2 g"));
}

void expect_linearised_properties_hold(const Scene& s) {
  SimulationOptions options;
  options.rocking = RockingModel::Linearized;
  const auto r = testing::simulate_within(s, options, kHangLimit);
  ASSERT_TRUE(r.has_value()) << "still running after " << kHangLimit.count() << " ms (a hang): " << s.description;
  const Problems p = check_run(s, *r, options.rtol);
  EXPECT_TRUE(p.empty()) << p.details << "\n  " << s.description;
}

TEST(PropertyRegressions, LinearisedLiftOffThatFlightWouldUndo) {
  // Linearised scene 677 (12 of 1000 alike, all squat): K2's pivot force reached zero with the
  // pivot held (Painleve), but in flight the pivot corner falls at 1.3 m/s^2 (g_eff 1.3 m/s^2
  // under the vertical pulse): lift-off and landing alternated at t = 0.2126 s until "no
  // progress". The lift-off is now held too, until K2's N is back positive.
  expect_linearised_properties_hold(pinned(
      RigidBody{0.18852729118697539, 0.18528094093375483, 0.22247799163672766, 185.71073577948025,
                1.6191154472681408, 0.35475110907076457},
      {1.347114008037424, std::nullopt, 0.47988991855731045},
      with_vertical(scaled(harmonic_motion(7.6041144619479262, 1.8886011495602615, 2.942126325110765, 0,
                                           0.20000000000000001),
                           1.0951553012747774),
                    pulse_motion(3, -8.4703700414616669, 1.9172825424857456, 2.6875266552900428)),
      "linearised scene 677: off-centre body b/h 0.85, mu_s 1.35, e 0.48, harmonic 0.2 g + 0.9 g vertical pulse"));
  // Linearised scene 90: a squat block (b/h 1.38) under a one-cosine pulse, the same
  // alternation at t = 0.2964 s and theta = 0.10 rad, without vertical motion (K2's closed form).
  expect_linearised_properties_hold(pinned(
      make_body({3.05505496304293, 2.2104480721604567, 34.929780624895344}),
      {1.4494156587029925, 1.4494156587029925, 0.0096029406109570115},
      scaled(pulse_motion(1, -14.633575071942454, 1.0535014456649996, 0), 1.4119191029458769),
      "linearised scene 90: block b/h 1.38, mu_s = mu_k 1.45, e 0.01, one-cosine pulse 2.1 g"));
}

TEST(PropertyRegressions, LinearisedSlideRockStepThroughAPainleveTrialState) {
  // Linearised scene 618: the first Dormand-Prince step of slide-rock after an impact (0.3 s
  // proposed) put a trial stage at theta = -3.8 rad, where slide-rock has no solution, and the
  // run ended in "step size underflow in mode slide_rock" at t = 2.4524 s instead of shortening
  // the step.
  expect_linearised_properties_hold(pinned(
      make_body({0.10990693271683231, 0.19003795466328133, 1796.8239723963661}),
      {0.63520427346716368, std::nullopt, 0.28190170210064547},
      scaled(harmonic_motion(5.7349571261470249, 11.126501628891839, 2.3473191573926, 0, 0), 0.93338847065843522),
      "linearised scene 618: block b/h 0.58, mu_s 0.64, e 0.28, harmonic 5.7 Hz 1.1 g"));
}

TEST(PropertyRegressions, GivenRestitutionCreatesNoEnergyOnAnOffCentreBody) {
  // A given angular-velocity ratio e applied at an impact from the corner with the smaller I_O to
  // the one with the larger multiplied the kinetic energy by e^2 I_O,new / I_O,old, above 1 for
  // e = 1 (18 random scenes with a given e on an off-centre body gained energy at impacts).
  // Free rocking from the left corner (b_l = 0.1 m) onto the right one (b_r = 0.2 m): a rigid
  // impact cannot create energy, and without friction work the energy cannot grow.
  SimulationOptions o;
  o.initial.theta = -0.5 * corner_alpha(kOffCentre, Corner::Left);
  o.after_motion_s = 0.0;
  const SimulationResult r = simulate(kOffCentre, {1.0, 1.0, 1.0}, testing::still(2.0), o);
  ASSERT_GE(r.impacts, 3);
  EXPECT_GE(r.energy.impact_j, -1e-12 * r.energy.initial_j);
  EXPECT_LE(r.energy.final_j, r.energy.initial_j * (1 + 1e-9));
}

}  // namespace
}  // namespace plinth

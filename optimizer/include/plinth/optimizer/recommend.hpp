#pragma once
// Recommend the static friction coefficient of a pad so that an object, under a set of ground
// motions, never rocks (or stays under a theta/alpha limit) and slides less than its clearance,
// robustly to the pad's uncertainty (docs/recommend.md).
//
//   RecommendProblem problem{...};
//   Recommendation r = recommend(problem, RecommendOptions{});
//   r.feasible(), r.recommended_mu_s, r.mu_lo, r.mu_hi, r.upper.motion, r.diagnosis ...
//
// Method in brief: for every motion, the rocking bound (lowest nominal mu_s at which the
// rocking limit is broken at the worst corner of the uncertainty box: high mu_s, high mu_k)
// and the sliding bound (highest mu_s below it at which the slide exceeds the clearance, at the
// low corner) are bracketed by a coarse log-spaced scan and polished with NLopt's DIRECT-L (a
// global derivative-free search inside the bracket) until the bracket is below mu_tol; the
// window is the friction range where no more motions fail than the requirement allows. With a
// BasePlate the plate half-width is chosen first (a 1-D branch and bound on margin - cost), and
// the window and everything after it are for the object on that plate.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "plinth/objects/range.hpp"
#include "plinth/objects/body.hpp"
#include "plinth/objects/criteria.hpp"
#include "plinth/objects/ground_motion.hpp"
#include "plinth/optimizer/limit.hpp"
#include "plinth/optimizer/orientation.hpp"
#include "plinth/optimizer/recommend_diagnosis.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth {

// One catalogue pad: the range of mu_s it gives against the usual support, and where the
// numbers come from (docs/pads.md).
struct PadMaterial {
  std::string name;
  double mu_s_min = 0.0;
  double mu_s_max = 0.0;
  std::string source;
  // false: a test support (the seed's Table 1), kept to compare with the paper, never to buy;
  // such an entry is never recommended nor ranked (docs/pads.md).
  bool purchasable = true;
  bool operator==(const PadMaterial&) const = default;
};

// What the recommendation must be robust to. The worst corners are evaluated: the rocking
// limit at mu_s (1 + scatter), mu_k = mu_k_ratio_max mu_s; the sliding limit at
// mu_s (1 - scatter), mu_k = mu_k_ratio_min mu_s; both at restitution_max (more rocking
// energy kept per impact), or Housner's e when no range is given.
struct PadUncertainty {
  // relative: the pad's true mu_s is within nominal x (1 +- scatter); 20 %: docs/pads.md "Scatter"
  double mu_s_scatter = 0.20;
  double mu_k_ratio_min = 0.80;  // mu_k / mu_s range; the seed's fit is 0.88
  double mu_k_ratio_max = 0.95;
  std::optional<double> restitution_min, restitution_max;  // nullopt: Housner's value
  bool operator==(const PadUncertainty&) const = default;
};

struct RecommendLimits {
  // nullopt: no uplift at all (the default). Otherwise max |theta| / alpha allowed (0..1).
  std::optional<double> max_theta_over_alpha;
  // Peak absolute horizontal acceleration of the body (fragile contents), m/s^2. It grows
  // with friction, so it caps mu_s from above like the rocking limit.
  std::optional<double> max_abs_acceleration_mps2;
  // The seed's enlarged slide-rock region for harmonic input (eq. 3.2, gamma convention fixed:
  // docs/recommend.md): uplift is predicted whenever the peak demand ratio
  // max_t |a_h(t)| / (g + a_v(t)) exceeds b/h, whatever mu_s (with no vertical channel: PGA > g b/h).
  // Applied to the motions marked harmonic in RecommendProblem::harmonic; conservative.
  // Under the rigid criterion only (the safeguard criterion contains it: FS >= 1, all motions).
  bool enlarged_slide_rock = false;
  bool operator==(const RecommendLimits&) const = default;
};

// What decides uplift (docs/recommend.md "Criteria").
enum class UpliftCriterion {
  // Default. A motion with demand ratio D = max |a_h| / (g + a_v) > b_eff / (FS h) is taken to
  // lift the object at any friction (the seed's eq. 3.2 generalised to every motion, with a
  // safety factor: its specimens rocked at D = 1.02 b/h where the rigid model forbids it).
  Safeguard,
  // The rigid model alone (a perfectly flat, rigid contact): the best case, for research.
  Rigid,
};
// The spec's "criterion" names.
inline constexpr std::array<EnumName<UpliftCriterion>, 2> kUpliftCriterionNames{
    {{UpliftCriterion::Safeguard, "safeguard"}, {UpliftCriterion::Rigid, "rigid"}}};
constexpr const auto& enum_names(UpliftCriterion) { return kUpliftCriterionNames; }
inline const char* to_string(UpliftCriterion c) { return name_in(kUpliftCriterionNames, c); }

// The safeguard criterion's parameters. b_eff = b_min (1 - footprint_loss_fraction) -
// footprint_loss_m, with b_min the narrower half-width (chamfers, worn edges, an uneven base and
// pad compression move the pivot inwards).
struct SafeguardCriterion {
  double safety_factor = 1.3;           // FS >= 1 on the demand ratio (docs/recommend.md)
  double footprint_loss_m = 0.0;        // absolute inward shift of the pivot, m
  double footprint_loss_fraction = 0.0; // or as a fraction of b_min, [0, 1)
  bool operator==(const SafeguardCriterion&) const = default;
};

// Half-width that the safeguard criterion lets the body tip about: b_min (1 - fraction) - loss.
double effective_half_width(const RigidBody& body, const SafeguardCriterion& sg);
// The demand ratio above which the safeguard criterion closes a motion: b_eff / (FS h).
double safeguard_limit_ratio(const RigidBody& body, const SafeguardCriterion& sg);
// The base-plate half-width at which a motion of demand ratio D passes the safeguard criterion:
// b_p with b_p (1 - fraction) - loss = FS D h, i.e. (FS D h + loss) / (1 - fraction).
double safeguard_plate_half_width(const RigidBody& body, const SafeguardCriterion& sg, double demand_ratio);

// Optional design variable: a thin, massless base plate centred under the CG that widens the
// footprint to half-width b_p on both sides (a wider footprint lifts at a larger acceleration).
// With it, recommend() chooses b_p in [max(min_half_width, narrower half-width), max_half_width]
// together with mu_s, maximising  J(b_p) = margin(b_p) - cost_weight * u(b_p), where margin is the
// smaller normalised margin of the window at b_p (1 - sqrt(mu_lo / mu_hi), at mu_s = sqrt(mu_lo
// mu_hi)) and u = (b_p - lower bound) / (upper bound - lower bound) in [0, 1] (docs/recommend.md).
struct BasePlate {
  double min_half_width_m = 0.0;
  double max_half_width_m = 0.0;
  double cost_weight = 0.0;  // margin given up per unit of normalised plate width u (>= 0)
  bool operator==(const BasePlate&) const = default;
};

// OrientationSweep (how the motion pairs are turned relative to the object): orientation.hpp.

// What the orientation sweep did (Recommendation::orientations).
struct OrientationSummary {
  std::vector<double> psi_deg;   // the orientations considered
  bool swept = true;             // false: a given orientation
  bool two_profiles = false;     // the depth axis has its own profile (two planar problems)
  int cases = 0;                 // motion x orientation x axis directions considered
  int screened_at_rest = 0;      // cases that cannot leave rest at any friction in range: not simulated
  int screened_by_rank = 0;      // cases left out by simulated_per_axis (and passing at the window's edges)
  int probed = 0;                // edge checks of ranked-out cases (two simulations each)
  int added_by_probe = 0;        // ranked-out cases that failed an edge check and joined the search
  int simulated = 0;             // planar cases passed to the friction search
  // Two profiles: depth cases at psi whose motion is the width axis's at psi +- 90 and under which
  // neither profile can lift (both slide as the same point mass): the width case answers for them.
  int same_as_width = 0;
};

struct RecommendProblem {
  RigidBody body;
  // The body seen along the footprint's depth axis (nullopt: the same as `body`). With it, or
  // with a motion pair, or with orientations.fixed_deg, recommend() runs the planar model along
  // each axis under the pair projected onto it (docs/physics.md "Two horizontal components").
  std::optional<RigidBody> depth_body;
  OrientationSweep orientations;
  double clearance_left_m = 0.0;   // slide allowed to the left (x < 0) before it falls / hits
  double clearance_right_m = 0.0;  // and to the right; equal values use max |x|
  std::vector<GroundMotion> motions;
  std::vector<bool> harmonic;      // per motion (or empty): eq. 3.2 applies to it
  RecommendLimits limits;
  PadUncertainty pad;
  double mu_s_min = 0.05;  // search bounds on the nominal mu_s
  double mu_s_max = 1.0;
  double required_fraction = 1.0;  // of the motions that must pass (0 < f <= 1)
  std::vector<PadMaterial> catalogue;
  std::optional<BasePlate> base_plate;
  UpliftCriterion criterion = UpliftCriterion::Safeguard;
  SafeguardCriterion safeguard;  // used when criterion == Safeguard
};

enum class BoundPolish {
  NloptDirect,  // NLopt GN_DIRECT_L inside the scan bracket, finished by bisection if needed
  Bisection,    // plain bisection on the sign change
};

struct RecommendOptions {
  // Simulator tolerances; the early-exit flags are set per question by recommend().
  SimulationOptions simulation;
  int scan_points = 16;            // log-spaced mu_s of the coarse scan over [mu_s_min, mu_s_max]
  double mu_tol = 1e-3;            // each bound is bracketed to within this (absolute mu_s)
  BoundPolish polish = BoundPolish::NloptDirect;
  int polish_max_evaluations = 40;  // NLopt evaluations per bracket before bisection takes over
  bool sensitivity = true;         // the +-sensitivity_step table
  double sensitivity_step = 0.10;  // relative change of each input
  // Motions whose own bound lies within this factor of a window bound are re-solved in the
  // sensitivity runs; the others keep their nominal bound (they are far from governing).
  double sensitivity_band = 1.5;
  int curve_points = 0;            // > 0: max theta/alpha and slide vs mu_s for every motion (report)
  // When nothing caps the friction from above (the window's top is mu_s_max), the
  // recommendation is the lowest friction with this relative margin above the clearance bound:
  // mu = mu_lo / (1 - margin), so it does not move with the search range (less friction also
  // transmits less acceleration to the contents).
  double uncapped_lower_margin = 0.20;
  double base_plate_tol_m = 1e-3;  // the needed / chosen base-plate half-width, to within this
  int base_plate_points = 9;       // plate half-widths of the coarse grid before the 1-D refinement
  int threads = 0;                 // over motions; 0 = hardware concurrency
  // Called from the calling thread's workers (serialised) with a stage name and 0..1.
  std::function<void(const std::string& stage, double fraction)> progress;
};

// The accepted ranges of the numeric options and problem fields, stated once: validate() checks
// them and the recommend spec's key tables (plinth/spec, docs/spec.md) are written from them, so
// that a value the spec accepts is one the library accepts and the reverse.
namespace recommend_ranges {
inline constexpr Range kScanPoints{2, 200};
inline constexpr Range kMuTol{0, 0.05, true, false};
inline constexpr Range kPolishMaxEvaluations{0, 10000};
inline constexpr Range kSensitivityStep{0, 0.45, true, false};
inline constexpr Range kSensitivityBand{1, 100};
inline constexpr Range kCurvePoints{0, 400};
inline constexpr Range kBasePlateTol{0, 1, true, false};  // m
inline constexpr Range kBasePlatePoints{2, 100};
inline constexpr Range kUncappedLowerMargin{0, 0.5};
inline constexpr Range kMaxThetaOverAlpha{0, 1, true, false};  // limits.max_theta_over_alpha
inline constexpr Range kScatter{0, 0.5};                        // pad.scatter
inline constexpr Range kRequiredFraction{0, 1, true, false};    // pad.requirement
inline constexpr Range kSafetyFactor{1, 10};                    // criterion.safety_factor
inline constexpr Range kFootprintLossFraction{0, 0.9};          // criterion.footprint_loss.fraction
}  // namespace recommend_ranges

// Throws std::invalid_argument naming the field (problem or options) that is out of range.
void validate(const RecommendProblem& problem, const RecommendOptions& options);

// The friction bound of one side and who sets it.
struct WindowBound {
  double mu_s = 0.0;
  int motion = -1;          // index into the problem's motions; -1 = the search bound closes it
  Limit limit = Limit::None;  // what closes it (SearchBound: nothing does)
  bool confirmed = false;   // direct simulation passed just inside and failed just outside
  double inside_mu_s = 0.0, outside_mu_s = 0.0;  // where the confirmation simulated
};

// A motion's result at one friction value (worst corners: slide at the low one, the rest at
// the high one).
struct MotionCheck {
  Mode mode_reached = Mode::Rest;  // the most severe mode reached (Mode's order is severity's)
  bool overturned = false;         // beyond every mode
  double max_slide_m = 0.0;
  double max_theta_over_alpha = 0.0;
  double max_slide_left_m = 0.0, max_slide_right_m = 0.0;  // per direction (low corner), exact
  double peak_abs_acceleration_mps2 = 0.0;
  bool passes = false;
};

// What a check reached as the outputs print it: "overturned", or the mode's name.
inline const char* reached_text(const MotionCheck& c) { return c.overturned ? "overturned" : to_string(c.mode_reached); }

struct MotionOutcome {
  std::string name;
  double pga_mps2 = 0.0;
  // max_t |a_h(t)| / (g + a_v(t)): the peak acceleration in g under the apparent gravity (= PGA / g
  // without a vertical channel); eq. 3.2 compares it with b/h. +inf if g + a_v <= 0 at a sample.
  double demand_ratio = 0.0;
  // This motion's own bounds (nominal mu_s): it breaks the upper limit at rock_bound and above
  // (+inf: not in the search range) and the clearance at slide_bound and below (-inf: never).
  double rock_bound = 0.0, slide_bound = 0.0;
  Limit rock_limit = Limit::None;  // which upper limit it breaks at rock_bound
  bool harmonic = false;
  std::optional<bool> enlarged_uplift;  // eq. 3.2's prediction (harmonic motions only)
  // At Recommendation::reference_mu_s (the recommended value, or the best friction when infeasible):
  // Safeguard criterion: D above b_eff / (FS h), so it is taken to lift the object at any friction.
  bool above_safeguard_limit = false;
  double rigid_rock_bound = 0.0;  // the rigid model's own rocking bound (best case)
  bool rigid_uplift_at_reference = false;  // the simulator's answer (high corner)
  std::optional<bool> criteria_agree;      // harmonic only: rigid model vs eq. 3.2
  MotionCheck at_reference;
  // Orientation runs: the worst orientation and axis, whose planar outcome this is; pga_mps2 and
  // demand_ratio are then the direction-independent peaks (RotD100), axis_demand_ratio the
  // worst case's own D along its axis.
  std::optional<double> orientation_deg;
  std::string axis;  // "width" or "depth"; "" for a planar run
  double axis_demand_ratio = NAN;
};

struct SensitivityRow {
  std::string input;   // "size", "aspect_ratio", "clearance", "intensity", "mu_k_ratio"
  double change = 0.0;  // relative, e.g. -0.1
  double mu_lo = 0.0, mu_hi = 0.0;
  bool feasible = false;
  Limit upper_limit = Limit::None;  // what closes this row's window above (SearchBound: nothing)
  bool contains_recommendation = false;  // recommended_mu_s lies in [mu_lo, mu_hi]
};

// A friction window and what closes it above and below (motion -1: the search range).
struct FrictionWindow {
  bool feasible = false;
  double mu_lo = NAN, mu_hi = NAN;
  int lower_motion = -1, upper_motion = -1;
  Limit lower_limit = Limit::None, upper_limit = Limit::None;
};

// One thing the user should know about the answer (docs/recommend.md "Warnings").
struct RecommendWarning {
  std::string code;     // stable identifier, e.g. "above_safeguard_limit"
  std::string message;  // one sentence
  int motion = -1;      // the motion it concerns (index), or -1
  std::string field;    // the input or result field it concerns ("object", "sensitivity"), or ""
};

// The base plate that lets the object pass the safeguard criterion (infeasible on its own).
struct SafeguardPlate {
  int motion = -1;                  // the motion that sets it (largest D among those that must pass)
  double demand_ratio = 0.0;        // its D
  double nominal_half_width_m = 0.0;  // (FS D h + loss) / (1 - fraction)
  // Sized with the sensitivity step on D h as well (the +intensity and +size rows), rounded up to
  // base_plate_tol: the recommended plate.
  double half_width_m = 0.0;
  // The demand the plate withstands over the governing one: (b_eff(plate) / h) / D (>= FS).
  double demand_margin = 0.0;
  FrictionWindow window;              // on the plate (safeguard criterion)
  double recommended_mu_s = NAN;      // on the plate, by the same rule as the object's own
};

// A catalogue pad against the window it should fall in (docs/recommend.md "Pads").
struct RankedPad {
  PadMaterial pad;
  bool fits = false;              // its whole mu_s range lies inside the window
  double overlap_fraction = 0.0;  // of its mu_s range inside the window (a single value: 0 or 1)
  // Relative gap to the window when they do not overlap: pad_min / mu_hi - 1 above it,
  // mu_lo / pad_max - 1 below it; 0 when they overlap.
  double gap = 0.0;
};

// The tilting-plane check of a candidate pad against the window [mu_lo, mu_hi]: a sample of the
// object's base material (or the object) on the pad, the pad tilted slowly until it slides; the
// tilt at which it starts gives mu_s = tan(angle) (the seed measured its Table 1 so).
struct AcceptanceTest {
  double mu_lo = NAN, mu_hi = NAN;           // the window the pad must fall in
  double angle_lo_deg = NAN, angle_hi_deg = NAN;  // atan(mu_lo), atan(mu_hi) in degrees
  int repeats = 5;  // tilts per pad (the spread of repeats is the pad's scatter)
  // The window the spread of the repeats is checked against: every repeat's angle must lie in
  // [angle_lo, angle_hi], and (max - min) / 2 of the repeats' tan(angle), over their mean, must
  // not exceed the scatter the recommendation assumed.
  double scatter = 0.0;
  bool on_base_plate = false;  // the window is that of the object on the safeguard plate
};

// The purchasable catalogue ranked against [mu_lo, mu_hi]: the pads that fit wholly first, then
// by overlap fraction (largest first), then by gap (smallest first), then by how near the pad's
// centre is to reference_mu_s (|log(mid / reference)|), ties by name. With no window
// (mu_lo, mu_hi not finite) the pads are ranked by |log(mid / reference_mu_s)|, all with fits
// false. Test-only entries (purchasable false) are left out.
std::vector<RankedPad> rank_pads(const std::vector<PadMaterial>& catalogue, double mu_lo, double mu_hi,
                                 double reference_mu_s);
// The tilting-plane acceptance test of a window (angles in degrees).
AcceptanceTest acceptance_test(double mu_lo, double mu_hi, double scatter, int repeats = 5);

struct FrictionCurve {  // nominal pad (mid mu_k ratio), full simulation at each mu_s
  std::vector<double> mu_s;
  std::vector<std::vector<double>> max_theta_over_alpha;  // [motion][k]
  std::vector<std::vector<double>> max_slide_m;           // [motion][k]
};

// The base plate chosen with mu_s (RecommendProblem::base_plate given and some plate opens the
// window). The objective J = margin - cost_weight * normalised_width is maximised.
struct PlateDesign {
  double half_width_m = 0.0;                    // chosen b_p
  double lower_m = 0.0, upper_m = 0.0;          // the range searched
  double cost_weight = 0.0;
  double normalised_width = 0.0;                // u = (b_p - lower) / (upper - lower)
  double margin = 0.0;                          // 1 - sqrt(mu_lo / mu_hi) at b_p
  double cost = 0.0;                            // cost_weight * u
  double objective = 0.0;                       // margin - cost
  double narrowest_feasible_half_width_m = 0.0;  // where the window first opens (to tol_m)
  double tol_m = 0.0;
  int windows_evaluated = 0;                    // full window solves the plate search needed
  bool set_by_enlarged_criterion = false;       // eq. 3.2 closed the window of a narrower plate
};

enum class RecommendTermination {
  Feasible,    // a window exists; recommended_mu_s inside it
  Infeasible,  // no friction in the search range meets every limit; see diagnosis
};

struct Recommendation {
  RecommendTermination termination = RecommendTermination::Infeasible;
  bool feasible() const { return termination == RecommendTermination::Feasible; }
  double recommended_mu_s = NAN;
  double reference_mu_s = NAN;  // where per_motion[i].at_reference was simulated
  double mu_lo = NAN, mu_hi = NAN;  // the window [mu_lo, mu_hi] of nominal mu_s
  // The bounds and who sets them. When infeasible: upper = the motion and limit that cap the
  // friction (at best_mu_s, or mu_s_min when nothing passes), lower = the motion that then
  // slides too far; confirmed is false there.
  WindowBound lower, upper;
  // Normalised margins at the recommendation: mu_hi / mu - 1 and 1 - mu_lo / mu.
  double margin_upper = NAN, margin_lower = NAN;
  // "safeguard" (the default criterion), or under the rigid criterion "rigid" /
  // "enlarged_slide_rock" (eq. 3.2 closed a harmonic motion or a narrower plate).
  std::string criterion = "rigid";
  UpliftCriterion uplift_criterion = UpliftCriterion::Safeguard;
  SafeguardCriterion safeguard;     // its parameters (as used)
  double safeguard_limit_ratio = NAN;  // b_eff / (FS h) of the object (on a chosen plate)
  // The rigid model's window: the best case of a perfectly flat, rigid contact. Never the
  // recommendation when the safeguard criterion closes a motion.
  FrictionWindow rigid_window;
  // How the recommendation was placed: "geometric_mean" (capped above by a motion),
  // "lowest_with_margin" (nothing caps it: mu_lo / (1 - uncapped_lower_margin)),
  // "search_bound_mean" (the rule's point is beyond mu_s_max), and "robust_" + either when the
  // sensitivity rows moved it to their common window.
  std::string placement;
  // Every sensitivity row's window contains the recommendation (true when there is no table).
  bool robust = true;
  std::vector<std::string> failing_rows;  // "intensity+0.1", ... (robust == false)
  std::vector<RecommendWarning> warnings;
  std::optional<SafeguardPlate> safeguard_plate;  // infeasible by the safeguard criterion
  std::vector<PadMaterial> pads;    // purchasable catalogue entries whose range lies inside the window
  // The purchasable catalogue ranked against the window (on the safeguard plate when the object
  // needs one; against reference_mu_s when there is no window at all): rank_pads().
  std::vector<RankedPad> pads_ranked;
  // The tilting-plane test for a candidate pad (the window, or the plate's window); nullopt when
  // there is no window to test against.
  std::optional<AcceptanceTest> acceptance_test;
  std::vector<MotionOutcome> per_motion;
  std::vector<SensitivityRow> sensitivity;
  std::optional<FrictionCurve> curves;
  std::optional<OrientationSummary> orientations;  // when the orientation runs were used

  // What the curator's sentences say (plinth/report/recommend_text.hpp writes them): what closes
  // the window, or when infeasible why (which motion, which limit) and what would open it.
  RecommendDiagnosis diagnosis;
  std::optional<double> clearance_needed_m;        // at the best friction (just below mu_hi), both sides
  std::optional<double> clearance_needed_left_m, clearance_needed_right_m;
  std::optional<double> best_mu_s;                 // the friction used for clearance_needed_m
  // Infeasible: the plate half-width that would open the window (searched up to 5x the object's
  // half-width when the problem has no base_plate). Feasible with a base_plate: the chosen one.
  std::optional<double> base_plate_half_width_m;
  std::optional<PlateDesign> base_plate;           // the design, when a plate was chosen

  int required_motions = 0;  // how many must pass
  long simulations = 0;      // simulator calls
  long numerical_failures = 0;  // runs that ended in NumericalFailure / EventCapReached (counted as failing)
  double wall_time_s = 0.0;
  ToleranceReport tolerances;  // the simulator's settings
  double mu_tol = 0.0;

};

Recommendation recommend(const RecommendProblem& problem, const RecommendOptions& options = {});

// The warnings of a finished recommendation (codes in docs/recommend.md "Warnings"); recommend()
// fills Recommendation::warnings with them.
std::vector<RecommendWarning> recommend_warnings(const RecommendProblem& problem, const RecommendOptions& options,
                                                 const Recommendation& result);

// shenton_slide_rock_boundary, enlarged_criterion_uplift (eq. 3.2) and peak_demand_ratio:
// plinth/objects/criteria.hpp.

// The body on a base plate of half-width b_p (massless, thin, centred under the CG).
RigidBody on_base_plate(const RigidBody& body, double half_width_m);

}  // namespace plinth

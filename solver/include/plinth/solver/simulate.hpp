#pragma once
// The simulator: a planar rigid body on a base with horizontal and vertical acceleration,
// unilateral contact at its two base corners, Coulomb friction (mu_s to stick, mu_k while
// slipping). Equations, conventions and the mode-transition table: docs/physics.md.
//
//   SimulationResult r = simulate(body, surface, motion, options);
//
// A pure function: no globals, no I/O; thread-safe.

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "plinth/objects/body.hpp"
#include "plinth/objects/enum_names.hpp"
#include "plinth/objects/ground_motion.hpp"

namespace plinth {

enum class Mode { Rest, Slide, Rock, SlideRock, Flight };
// Rock and SlideRock carry the pivot corner in State::pivot. The names are the JSON vocabulary.
inline constexpr std::array<EnumName<Mode>, 5> kModeNames{{{Mode::Rest, "rest"},
                                                           {Mode::Slide, "slide"},
                                                           {Mode::Rock, "rock"},
                                                           {Mode::SlideRock, "slide_rock"},
                                                           {Mode::Flight, "flight"}}};
constexpr const auto& enum_names(Mode) { return kModeNames; }
inline const char* to_string(Mode m) { return name_in(kModeNames, m); }

enum class RockingModel {
  Nonlinear,   // full equations (seed eq. 2.5 generalised), the default
  Linearized,  // small-angle rocking, closed form between samples (slender bodies)
};
inline constexpr std::array<EnumName<RockingModel>, 2> kRockingModelNames{
    {{RockingModel::Nonlinear, "nonlinear"}, {RockingModel::Linearized, "linearized"}}};
constexpr const auto& enum_names(RockingModel) { return kRockingModelNames; }
inline const char* to_string(RockingModel r) { return name_in(kRockingModelNames, r); }

enum class EventKind { Slip, Stick, Reverse, Uplift, Impact, Landing, Liftoff, PivotSlip,
                       PivotStick, Overturn, ZenoRest, EndOfMotion };
inline constexpr std::array<EnumName<EventKind>, 12> kEventKindNames{{{EventKind::Slip, "slip"},
                                                                      {EventKind::Stick, "stick"},
                                                                      {EventKind::Reverse, "reverse"},
                                                                      {EventKind::Uplift, "uplift"},
                                                                      {EventKind::Impact, "impact"},
                                                                      {EventKind::Landing, "landing"},
                                                                      {EventKind::Liftoff, "liftoff"},
                                                                      {EventKind::PivotSlip, "pivot_slip"},
                                                                      {EventKind::PivotStick, "pivot_stick"},
                                                                      {EventKind::Overturn, "overturn"},
                                                                      {EventKind::ZenoRest, "zeno_rest"},
                                                                      {EventKind::EndOfMotion, "end_of_motion"}}};
constexpr const auto& enum_names(EventKind) { return kEventKindNames; }
inline const char* to_string(EventKind k) { return name_in(kEventKindNames, k); }

// The body's state relative to the base. x is the slide: the horizontal displacement of the
// base corner the body stands (or would stand) on, from its position at t = 0; theta > 0 is
// rotation about the right corner. y is the height of that corner above the base (flight).
struct State {
  double x = 0.0, x_dot = 0.0;
  double theta = 0.0, theta_dot = 0.0;
  double y = 0.0, y_dot = 0.0;
};

struct InitialState {
  double theta = 0.0;      // rad, e.g. free rocking released from a tilt
  double theta_dot = 0.0;  // rad/s
  double x = 0.0;          // m
  double x_dot = 0.0;      // m/s (relative to the base)
};

// A point of the body in body coordinates: origin at the base point below the CG,
// x to the right, y up (the top-face centre of a block is {0, 2h}).
struct BodyPoint {
  std::string name;
  double x_m = 0.0;
  double y_m = 0.0;
};

enum class Channel { Theta, ThetaDot, X, XDot, Y, YDot, Mode, NormalForce, FrictionForce,
                     CgAcceleration, PointAcceleration, GroundAcceleration };
// The built-in channels' names; a PointAcceleration is named "<point>_acceleration" after its
// BodyPoint, so it has no row here (to_string gives "?").
inline constexpr std::array<EnumName<Channel>, 11> kChannelNames{{{Channel::Theta, "theta"},
                                                                  {Channel::ThetaDot, "theta_dot"},
                                                                  {Channel::X, "x"},
                                                                  {Channel::XDot, "x_dot"},
                                                                  {Channel::Y, "y"},
                                                                  {Channel::YDot, "y_dot"},
                                                                  {Channel::Mode, "mode"},
                                                                  {Channel::NormalForce, "normal_force"},
                                                                  {Channel::FrictionForce, "friction_force"},
                                                                  {Channel::CgAcceleration, "cg_acceleration"},
                                                                  {Channel::GroundAcceleration, "ground_acceleration"}}};
constexpr const auto& enum_names(Channel) { return kChannelNames; }
inline const char* to_string(Channel c) { return name_in(kChannelNames, c); }
struct HistoryRequest {
  Channel channel = Channel::Theta;
  int point = -1;  // index into SimulationOptions::points for PointAcceleration
};

struct SimulationOptions {
  // Error control of the adaptive integrator (Dormand-Prince 5(4)): a step is accepted when
  // the scaled error max_i |err_i| / (atol + rtol |y_i|) <= 1. atol in rad, m and their rates;
  // unset: 1e-2 rtol, so that tightening rtol tightens every
  // part of the answer (effective_atol).
  double rtol = 1e-8;
  std::optional<double> atol;
  // Event times are located on the dense output to within this many seconds (and never below
  // 8 ulp of t); unset: 1e-2 rtol s (effective_event_tol).
  std::optional<double> event_tol_s;
  // A run stops with Termination::EventCapReached after this many events (hang guard).
  int max_events = 200000;
  RockingModel rocking = RockingModel::Nonlinear;
  double gravity_mps2 = kStandardGravity;
  InitialState initial;

  // |theta| at which the body counts as overturned (lying on its side for a block).
  double overturn_angle_rad = std::numbers::pi / 2;
  bool stop_on_overturn = true;      // end the run once overturned
  bool stop_at_first_uplift = false;  // end at the first uplift ("does it rock at all?")
  // After the record ends the run goes on (zero base motion) until the body rests, for at
  // most this long, so that the residual slide and rocking decay are complete.
  double after_motion_s = 10.0;
  // A rocking impact sequence whose remaining duration (sum of the geometric series of
  // half-cycles, docs/physics.md "Zeno") is below this is ended at its accumulation time.
  double zeno_tail_s = 1e-6;

  bool record_events = false;
  std::vector<BodyPoint> points;          // points whose absolute acceleration is tracked
  std::vector<HistoryRequest> histories;  // nothing requested costs nothing
  double history_dt_s = 0.0;              // output grid; 0 = the motion's first sample step
};

enum class Termination {
  EndOfMotion,       // reached the end of the record (plus the settling time)
  Overturned,        // |theta| reached overturn_angle_rad and stop_on_overturn was set
  FirstUplift,       // stop_at_first_uplift and the body lifted off
  EventCapReached,   // max_events events: the result so far, with a diagnostic
  NumericalFailure,  // e.g. step size underflow or an inconsistent contact problem
};
inline constexpr std::array<EnumName<Termination>, 5> kTerminationNames{
    {{Termination::EndOfMotion, "end_of_motion"},
     {Termination::Overturned, "overturned"},
     {Termination::FirstUplift, "first_uplift"},
     {Termination::EventCapReached, "event_cap_reached"},
     {Termination::NumericalFailure, "numerical_failure"}}};
constexpr const auto& enum_names(Termination) { return kTerminationNames; }
inline const char* to_string(Termination t) { return name_in(kTerminationNames, t); }

struct Event {
  double time_s = 0.0;
  EventKind kind = EventKind::Impact;
  Mode before = Mode::Rest, after = Mode::Rest;
  Corner pivot_before = Corner::Right, pivot_after = Corner::Right;
  State state;
};

struct History {
  std::vector<std::string> names;        // column names, "t" first
  std::vector<std::vector<double>> columns;  // columns[i][k], same length each
};

struct ModeTimes {
  double rest = 0.0, slide = 0.0, rock = 0.0, slide_rock = 0.0, flight = 0.0;
};

struct EnergyReport {
  // Work done on the body by the base's inertial load (relative frame), dissipated by friction
  // and at impacts, and the final mechanical energy (kinetic + potential, relative to rest).
  double input_j = 0.0, friction_j = 0.0, impact_j = 0.0, final_j = 0.0;
  double initial_j = 0.0;
  // initial + input - friction - impact - final: zero up to the integration tolerance.
  double balance_error_j = 0.0;
  // The largest kinetic energy any one impact added (0 if none did): the impact laws never add
  // energy, so anything above round-off is a defect.
  double max_impact_gain_j = 0.0;
};

struct ToleranceReport {
  double rtol = 0.0, atol = 0.0, event_tol_s = 0.0, zeno_tail_s = 0.0;
  RockingModel rocking = RockingModel::Nonlinear;
  int steps = 0;              // accepted integrator steps
  int rejected_steps = 0;
  int rhs_evaluations = 0;
};

struct SimulationResult {
  Termination termination = Termination::EndOfMotion;
  std::string message;

  double max_abs_theta = 0.0;
  double max_theta_over_alpha = 0.0;  // max |theta| / alpha of the pivot corner
  bool overturned = false;
  double overturn_time_s = NAN;
  double max_abs_slide = 0.0;
  // The largest excursions of x to the right (x > 0) and to the left (-x), both >= 0, m:
  // for a clearance that differs by direction. max_abs_slide = the larger of the two.
  double max_slide_right = 0.0, max_slide_left = 0.0;
  double residual_slide = 0.0;  // x at the end
  double slide_path = 0.0;      // total distance slid (integral of |x_dot|)
  int impacts = 0;
  ModeTimes time_in_mode;
  Mode first_mode = Mode::Rest;  // the mode it first left rest into
  double first_slip_time_s = NAN;
  double first_uplift_time_s = NAN;
  double peak_abs_acceleration_mps2 = 0.0;  // horizontal, absolute, at the CG
  std::vector<double> peak_point_acceleration_mps2;  // per SimulationOptions::points
  EnergyReport energy;
  ToleranceReport tolerances;
  double end_time_s = 0.0;
  State final_state;
  Mode final_mode = Mode::Rest;

  std::vector<Event> events;  // only with record_events
  History history;            // only with histories requested
};

// Throws std::invalid_argument for invalid inputs (body, surface, motion, options).
SimulationResult simulate(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
                          const SimulationOptions& options = {});

// Receives the requested histories row by row as the simulation produces them, instead of the
// whole History in memory (10^7 rows of a few channels would take about a gigabyte): first
// the column names ("t" first, as History::names), then one row of values per output time,
// in time order and in the order of the names. Rows go out as they are written; nothing is
// buffered between calls.
class HistorySink {
 public:
  virtual ~HistorySink() = default;
  virtual void columns(const std::vector<std::string>& names) = 0;
  virtual void row(std::span<const double> values) = 0;
};

// As simulate() above, with the histories sent to `sink` (SimulationResult::history stays
// empty). The rows are the ones the in-memory History would hold, bit for bit.
SimulationResult simulate(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
                          const SimulationOptions& options, HistorySink& sink);

// Throws std::invalid_argument naming the option when options are out of range.
void validate(const SimulationOptions& options);

// The tolerances in effect: the given atol and event_tol_s, else 1e-2 rtol each.
double effective_atol(const SimulationOptions& options);
double effective_event_tol(const SimulationOptions& options);

}  // namespace plinth

namespace plinth {

// Pre-screen (no integration): the peaks of a motion that decide whether a body can leave rest.
struct MotionPeaks {
  double max_abs_accel_h_mps2 = 0.0;
  double min_accel_v_mps2 = 0.0;  // most negative vertical acceleration (0 without vertical)
};
MotionPeaks motion_peaks(const GroundMotion& motion);

// True when the body certainly stays at rest under any motion with these peaks: the largest
// horizontal demand with the smallest apparent gravity is within both the friction bound
// mu_s g_eff and the uplift bounds g_eff b_c / h (docs/physics.md eq. R1-R3). Conservative:
// false does not mean it moves. Lets a caller skip simulations (e.g. over many friction values).
bool stays_at_rest(const MotionPeaks& peaks, const RigidBody& body, const Surface& surface,
                   double gravity_mps2 = kStandardGravity);

}  // namespace plinth

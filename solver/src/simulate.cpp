// The event-driven simulator: a mode machine (rest, slide, rock, slide-rock, flight) over
// piecewise-linear ground motion. Rest and slide are advanced in closed form sample by sample
// (flat_modes.cpp); rock, slide-rock and flight with Dormand-Prince 5(4), events located on its
// dense output (event_locator.hpp). docs/physics.md holds the equations, the transition table
// and the event functions.
//
// The Simulation owns the state of one run (time, contact state, the summary so far); the
// physics it calls are free functions of (model, forcing, state): dynamics.hpp, rock_rhs.hpp,
// transitions.hpp (mode decisions), impact_maps.hpp (impacts, landing, the Zeno end),
// guards.hpp, flat_modes.hpp, history_writer.hpp. Everything that runs at every step of an
// integrated mode is in this file, so that it inlines into the step loop:
//   run():        start, then per sample interval one advance of the current mode
//   integrate():  enter_mode, then per step: take_step, earliest_crossing, commit_to,
//                 handle_event (which may go on rocking in place)

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "dopri5.hpp"
#include "dynamics.hpp"
#include "event_locator.hpp"
#include "flat_modes.hpp"
#include "forcing.hpp"
#include "guards.hpp"
#include "history_writer.hpp"
#include "impact_maps.hpp"
#include "rock_rhs.hpp"
#include "transitions.hpp"
#include "plinth/objects/number_text.hpp"
#include "plinth/solver/simulate.hpp"
#include "plinth/solver/simulation_ranges.hpp"

namespace plinth {

void validate(const SimulationOptions& o) {
  // The message is built only on failure: simulate() validates on every call.
  auto require = [](bool ok, auto&& message) {
    if (ok) return;
    if constexpr (std::is_invocable_v<decltype(message)>) {
      throw std::invalid_argument(message());
    } else {
      throw std::invalid_argument(message);
    }
  };
  namespace ranges = simulation_ranges;
  // "<name> must be in <range>, got <x>" (with its unit), for the options whose message had none.
  const auto in_range = [&](double x, const Range& range, const char* name, const char* unit) {
    require(range.contains(x), [&] {
      return std::string(name) + " must be in " + range.text() + (*unit ? " " : "") + unit + ", got " + number_text(x);
    });
  };
  require(ranges::kRtol.contains(o.rtol), [&] { return "rtol must be in (0, 1), got " + number_text(o.rtol); });
  require(!o.atol || ranges::kAtol.contains(*o.atol), [&] { return "atol must be positive, got " + number_text(*o.atol); });
  require(!o.event_tol_s || ranges::kEventTol.contains(*o.event_tol_s), "event_tol must be positive");
  require(ranges::kMaxEvents.contains(o.max_events), "max_events must be positive");
  in_range(o.gravity_mps2, ranges::kGravity, "gravity", "m/s^2");
  require(ranges::kOverturnAngle.contains(o.overturn_angle_rad), "overturn_angle must be in (0, pi/2]");
  require(ranges::kAfterMotion.contains(o.after_motion_s), "after_motion must be >= 0");
  require(ranges::kZenoTail.contains(o.zeno_tail_s), "zeno_tail must be >= 0");
  require(ranges::kHistoryDt.contains(o.history_dt_s), "history_dt must be >= 0");
  const InitialState& i = o.initial;
  // A start tilt at or beyond the point of no return is not a run (the spec says so too).
  require(std::abs(i.theta) < o.overturn_angle_rad, [&] {
    return "initial.theta must be finite with |theta| < overturn_angle " + number_text(o.overturn_angle_rad) + " rad, got " +
           number_text(i.theta);
  });
  in_range(i.theta_dot, ranges::kInitialThetaDot, "initial.theta_dot", "rad/s");
  in_range(i.x, ranges::kInitialX, "initial.x", "m");
  in_range(i.x_dot, ranges::kInitialXDot, "initial.x_dot", "m/s");
  for (const HistoryRequest& r : o.histories)
    require(r.channel != Channel::PointAcceleration ||
                (r.point >= 0 && r.point < static_cast<int>(o.points.size())),
            "history of a point acceleration names a point that is not in options.points");
  for (const BodyPoint& p : o.points)
    require(std::isfinite(p.x_m) && std::isfinite(p.y_m), [&] { return "point '" + p.name + "' must be finite"; });
}

double effective_atol(const SimulationOptions& o) { return o.atol.value_or(1e-2 * o.rtol); }
double effective_event_tol(const SimulationOptions& o) { return o.event_tol_s.value_or(1e-2 * o.rtol); }

namespace {

using namespace detail;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Integrated states: rock [theta, theta', cos, sin | work]; slide-rock [theta, theta', x, x',
// cos, sin | work, friction, path]; flight [X, Y, theta, X', Y', theta' | work, 0, 0]. The
// components after the controlled ones are quadratures. Rock's error norm is over theta and
// theta' only: cos and sin follow theta, and their scaled local error stayed within 1.007 times
// theta's on every rock and rock_robust step (bench/README).
constexpr int kRockStates = 5, kRockControlled = 4, kRockChecked = 2;
constexpr int kStates = 9, kControlled = 6;
static_assert(kStates <= kMaxState);
// The first step after an impact, in units of |theta' / theta''|: 1.25 lobes of 2 |theta'/theta''|.
constexpr double kFirstLobeSteps = 2.5;

// -m P_c,y'' of corner r_c in flight (flight_corner_acc_y) from values only: a const function,
// so that its call at the step ends of a held lift-off leaves the step loop's registers alone.
[[gnu::const, gnu::noinline]] double held_lift_guard(double m, double g_eff, Vec2 r_c, double theta,
                                                     double theta_dot) {
  return m * (g_eff + theta_dot * theta_dot * rotate(theta, r_c).y);
}

class Simulation {
 public:
  // `clock_origin_s`: where the caller's clock starts (messages give times on it).
  Simulation(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
             const SimulationOptions& options, HistorySink* sink, double clock_origin_s);
  SimulationResult run();

 private:
  // --- state ---------------------------------------------------------------------------
  Model model_;
  const GroundMotion& motion_;
  const SimulationOptions& opt_;
  const double atol_ = effective_atol(opt_), event_tol_ = effective_event_tol(opt_);
  const double clock_origin_s_;
  SimulationResult res_;

  double t_ = 0.0, t_record_end_ = 0.0, t_final_ = 0.0;
  std::size_t k_ = 0;  // current sample interval
  ContactState st_;
  double h_next_ = 0.0;
  bool done_ = false;
  int events_ = 0, stalled_events_ = 0;
  double last_event_time_ = -kInf;
  bool left_rest_ = false;
  bool quiet_ = false;       // a committed transition records no event (the caller records one)
  // Decisions suspended while no contact mode is consistent (docs/physics.md), bits of kHold*:
  // Painleve's held pivot (the pivot-slip guard is suspended while negative) and K2's held
  // lift-off (the lift guard is flight's consistency, -m P_c,y'', until N is back positive).
  static constexpr unsigned kHoldPivot = 1, kHoldLift = 2;
  unsigned holds_ = 0;
  bool potential_is_linear_ = false;  // the energy report's potential is K2's (mode_changed)
  // The overturn guard's angle: +inf once it has overturned and the run goes on (reported once).
  double overturn_guard_angle_ = opt_.overturn_angle_rad;
  HistoryCollector collector_;
  HistoryWriter history_;

  TransitionContext context() const { return {model_, atol_}; }
  Segment segment() { return segment_at(motion_, t_, t_record_end_, t_final_, k_); }

  // --- bookkeeping ---------------------------------------------------------------------
  // Commits a mode decision: its state, its impact's energy, and the mode change's bookkeeping.
  void commit(const Transition& t);
  void mode_changed(Mode before, Corner pivot_before, EventKind kind);
  void switch_potential();
  void record_event(EventKind kind, Mode before, Corner pivot_before);
  // An impact's energy loss; no impact law adds energy (impact_maps.hpp), so a gain is round-off.
  void book_impact(double energy_before, double energy_after) {
    res_.energy.impact_j += energy_before - energy_after;
    res_.energy.max_impact_gain_j = std::max(res_.energy.max_impact_gain_j, energy_after - energy_before);
    assert(energy_after <= energy_before + 1e-9 * std::abs(energy_before) + 1e-300);
  }
  void fail(const std::string& why) {
    res_.termination = Termination::NumericalFailure;
    res_.message = why + " at t = " + number_text(clock_origin_s_ + t_) + " s";
    done_ = true;
  }
  State current_state() const;
  // The mechanical energy of the report: while rocking linearised, with K2's potential.
  double reported_energy(const Kinematics& k) const {
    if (!potential_is_linear_) return mechanical_energy(model_, k.G_disp, k.G_vel, k.theta_dot);
    return mechanical_energy(model_, {}, k.G_vel, k.theta_dot) + linear_potential(st_.pivot, st_.theta);
  }
  // K2's potential energy about corner c, m g R_c (s_c alpha_c theta - theta^2 / 2): the one its
  // equation of motion conserves (the true one is m g (R_c cos(alpha_c - s_c theta) - h)).
  double linear_potential(Corner c, double theta) const {
    const int i = index(c);
    return model_.m * model_.g * model_.radius[i] * (side(c) * model_.alpha[i] * theta - 0.5 * theta * theta);
  }
  // Of the current mode and state; without forces, a pivot mode's theta'', accelerations and
  // contact forces are left zero (an impact needs only positions and velocities).
  Kinematics kinematics(const Forcing& f, bool forces = true) const;
  // The summary's maxima at one instant (inline: it runs at every step end).
  void observe(const Kinematics& k, const Forcing& f) {
    const double abs_theta = std::abs(k.theta);
    res_.max_abs_theta = std::max(res_.max_abs_theta, abs_theta);
    const Corner c = k.theta >= 0 ? Corner::Right : Corner::Left;
    res_.max_theta_over_alpha = std::max(res_.max_theta_over_alpha, abs_theta / model_.alpha[index(c)]);
    if (st_.mode != Mode::Rock) observe_slide(slide_x());  // a sticking pivot does not slide
    res_.peak_abs_acceleration_mps2 = std::max(res_.peak_abs_acceleration_mps2, std::abs(k.G_acc.x + f.a_h));
    if (!opt_.points.empty()) observe_points(k, f);
  }
  void observe_points(const Kinematics& k, const Forcing& f);  // peak accelerations of options.points
  // Writes the rows whose output times fall in [current, t_end) (or up to t_end inclusive);
  // state_at(t) must set the simulation state to time t (it is restored by the caller).
  void emit_outputs_until(double t_end, bool inclusive, const auto& state_at) {
    if (!history_.active()) return;
    while (history_.due(t_end, inclusive)) {
      const Forcing f = state_at(history_.next_time());
      history_.write(model_, current_state(), st_.mode, kinematics(f), f);
    }
  }
  double slide_x() const;
  void observe_slide(double x);

  // --- modes ---------------------------------------------------------------------------
  void start();
  void advance_rest(const Segment& s);    // flat_modes.cpp
  void skip_resting_samples();            // flat_modes.cpp
  // Inlined into run()'s sample loop as it always was: the compiler's own choice flips with the
  // size of this file (out of line it cost +3.8 % of the slide scene's instructions).
  [[gnu::always_inline]] inline void advance_slide(const Segment& s);  // flat_modes.cpp
  void advance_integrated(const Segment& s);
  // Integrates from t_ over `s` and the sample intervals after it until an event that changes the
  // mode (a rocking impact that keeps it rocking is handled inside), the end of the record or done_.
  void integrate(Segment s, StepperStats& stats);
  void rocking_impact(double theta_dot_before, double slip_velocity, const Forcing& f);
  void landing(Corner c, const Forcing& f);

  // --- the integrated modes' stages ----------------------------------------------------
  // What handle_event leaves: the mode ended (integrate returns to run()), or a rocking impact
  // kept the body rocking about the other corner at the same instant (the same state layout:
  // integrate goes on in place with the new pivot).
  enum class AfterEvent { ModeEnded, RocksOn };
  // The mode's start at t_: the pivot's RHS, state, derivative, guards and the first step.
  void enter_mode(StepperStats& stats);
  // One accepted step from t_ (false: the run failed); t_ and the state vector are its end.
  [[gnu::always_inline]] inline bool take_step(StepperStats& stats);
  // The earliest guard crossing in (t_start, t_], if the step-end pre-test finds one due.
  [[gnu::always_inline]] inline Crossing earliest_crossing(double t_start);
  // Out of line: it runs at events and turning points only, and inlined it would weigh on the
  // inlining of the step loop.
  [[gnu::noinline]] Crossing locate_crossing(double t_start);
  // Moves the run to t_stop (<= t_): state, outputs, quadratures, time in mode, observation.
  [[gnu::always_inline]] inline void commit_to(double t_start, double t_stop);
  [[gnu::noinline]] AfterEvent handle_event(Guard event, const Forcing& f);

  // Integrated-mode state packing.
  int state_size() const { return st_.mode == Mode::Rock ? kRockStates : kStates; }
  int controlled_size() const { return st_.mode == Mode::Rock ? kRockControlled : kControlled; }
  void pack(StateVec& y) const;
  void unpack(const StateVec& y);
  bool derivatives(const Segment& s, double t, const StateVec& y, StateVec& dy) const;
  void probe(const Segment& s, double t, const StateVec& y, Probe& p) const;
  // The rock case of probe(): it runs at every rocking step end, so it is always inlined into
  // the step loop; probe() itself is not inlined (at every probe site it cost more, bench/README).
  [[gnu::always_inline]] void rock_probe(const Segment& s, double t, const StateVec& y, Probe& p) const {
    auto& g = p.guard;
    const Forcing f = s.at(t);
    set_angle_guards(st_.pivot, overturn_guard_angle_, y, g);
    const PivotDynamics d = rock_dynamics(model_, st_.pivot, Angle{y[0], y[2], y[3]}, y[1], f);
    g[guard_index(Guard::PivotSlip)] = friction_slack(model_.mu_s, d.contact_force.y, d.contact_force.x);
    g[guard_index(Guard::Lift)] = d.contact_force.y;
    for (Guard other : {Guard::PivotStick, Guard::LandLeft, Guard::LandRight}) g[guard_index(other)] = kInf;
    // p.kin's other fields are never written (a probe is all observe() needs) and stay zero.
    p.kin.theta = y[0];
    p.kin.theta_dot = y[1];
    p.kin.theta_ddot = d.theta_ddot;
    p.kin.G_acc = model_.inverse_mass * d.contact_force - Vec2{f.a_h, f.g_eff(model_)};
  }
  // While K2's lift-off is held, the lift guard is -m P_c,y'' of the pivot corner in flight
  // (held_lift_guard): positive while flight would land at once, zero where it becomes consistent.
  void hold_lift_guard(const Forcing& f, Probe& p) const {
    p.guard[guard_index(Guard::Lift)] = held_lift_guard(model_.m, f.g_eff(model_), model_.corner_vector(st_.pivot),
                                                        p.kin.theta, p.kin.theta_dot);
  }
  // At a step end while a decision is held: a hold ends once its mode is consistent again.
  [[gnu::always_inline]] void update_holds(const Forcing& f, Probe& p) {
    if ((holds_ & kHoldPivot) && p.guard[guard_index(Guard::PivotSlip)] > 0.0) holds_ &= ~kHoldPivot;
    if (!(holds_ & kHoldLift)) return;
    if (p.guard[guard_index(Guard::Lift)] > 0.0) {
      holds_ &= ~kHoldLift;  // the pivot pushes again (rock_probe left N there)
    } else {
      hold_lift_guard(f, p);
    }
  }
  // The integrator's working storage: integrate() runs a mode from its start to a mode change or
  // the record's end (across samples the state, derivative and guards carry over in it), and kept
  // here it is not re-initialised at every call.
  struct Stepper {
    Segment s;                // the sample interval being integrated
    RockRhs rock;             // rock's RHS on s about the pivot
    bool closed_form = false; // linearised rocking without vertical motion: exact steps
    LinearRocking exact;      // the closed form on the current step
    double t_x = 0.0;         // K2's lever of a_h (its work rate), set with the pivot
    StateVec y{}, dy{};
    Probe* p0 = nullptr;      // the guards at the step start and end; swapped, not copied
    Probe* p1 = nullptr;
    DenseStep step;
    Probe probe_a, probe_b, pm;
  } run_;
  // The state at t inside the current step (cos, sin and the work of K2's closed form are set
  // at step ends and stops only: its event functions do not read them).
  void interpolate(double t, StateVec& y) const {
    if (!run_.closed_form) return run_.step.eval(t, y);
    run_.exact.eval(t, y[0], y[1]);
  }
};

// ------------------------------------------------------------------------------------------

Simulation::Simulation(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
                       const SimulationOptions& options, HistorySink* sink, double clock_origin_s)
    : model_(make_model(body, surface, options)),
      motion_(motion),
      opt_(options),
      clock_origin_s_(clock_origin_s),
      collector_(res_.history),
      history_(options, motion, motion.end_time() + options.after_motion_s, sink ? sink : &collector_) {
  t_ = motion.start_time();
  t_record_end_ = motion.end_time();
  t_final_ = t_record_end_ + options.after_motion_s;
  res_.tolerances = {options.rtol, atol_, event_tol_, options.zeno_tail_s, options.rocking, 0, 0, 0};
  res_.peak_point_acceleration_mps2.assign(options.points.size(), 0.0);
  if (history_.active()) {
    collector_.expect_rows(history_.expected_rows());
    (sink ? *sink : static_cast<HistorySink&>(collector_)).columns(history_names(options));
  }
}

State Simulation::current_state() const {
  State s;
  if (st_.mode == Mode::Flight) {
    const Corner c = st_.theta >= 0 ? Corner::Right : Corner::Left;
    const Vec2 r = model_.corner_vector(c);
    const Vec2 P = Vec2{st_.X, model_.h + st_.Y} + rotate(st_.theta, r);
    const Vec2 Pd = Vec2{st_.X_dot, st_.Y_dot} + st_.theta_dot * rotate_derivative(st_.theta, r);
    s.x = P.x - r.x;
    s.x_dot = Pd.x;
    s.y = P.y;
    s.y_dot = Pd.y;
  } else {
    s.x = st_.x;
    s.x_dot = st_.x_dot;
  }
  s.theta = st_.theta;
  s.theta_dot = st_.theta_dot;
  return s;
}

double Simulation::slide_x() const { return current_state().x; }

void Simulation::observe_slide(double x) {
  res_.max_slide_right = std::max(res_.max_slide_right, x);
  res_.max_slide_left = std::max(res_.max_slide_left, -x);
  res_.max_abs_slide = std::max(res_.max_slide_right, res_.max_slide_left);
}

Kinematics Simulation::kinematics(const Forcing& f, bool forces) const {
  Kinematics k;
  const Vec2 load{f.a_h, f.g_eff(model_)};
  switch (st_.mode) {
    case Mode::Rest: {
      const FlatForces ff = rest_forces(model_, f);
      k.G_disp = {st_.x, 0.0};
      k.normal_force = ff.normal_left + ff.normal_right;
      k.friction_force = ff.friction;
      break;
    }
    case Mode::Slide: {
      const FlatForces ff = slide_forces(model_, f, st_.sigma);
      k.G_disp = {st_.x, 0.0};
      k.G_vel = {st_.x_dot, 0.0};
      k.G_acc = {slide_acceleration(model_, f, st_.sigma), 0.0};
      k.normal_force = ff.normal_left + ff.normal_right;
      k.friction_force = ff.friction;
      k.slip_velocity = st_.x_dot;
      break;
    }
    case Mode::Rock:
    case Mode::SlideRock: {
      const Vec2 r = model_.corner_vector(st_.pivot);
      const Vec2 P{st_.x + r.x, 0.0};
      const Angle a = Angle::of(st_.theta);
      k.theta = st_.theta;
      k.theta_dot = st_.theta_dot;
      k.G_disp = P - rotate(a, r) - Vec2{0.0, model_.h};
      const Vec2 t = rotate_derivative(a, r);
      if (st_.mode == Mode::Rock) {
        k.G_vel = -st_.theta_dot * t;
      } else {
        k.G_vel = Vec2{st_.x_dot, 0.0} - st_.theta_dot * t;
        k.slip_velocity = st_.x_dot;
      }
      if (!forces) break;
      PivotDynamics d;
      if (st_.mode == Mode::Rock) {
        d = rock_dynamics(model_, st_.pivot, a, st_.theta_dot, f);
      } else {
        slide_rock_dynamics(model_, st_.pivot, st_.sigma, a, st_.theta_dot, f, d);
      }
      k.theta_ddot = d.theta_ddot;
      k.G_acc = model_.inverse_mass * d.contact_force - load;
      k.normal_force = d.contact_force.y;
      k.friction_force = d.contact_force.x;
      break;
    }
    case Mode::Flight:
      k.theta = st_.theta;
      k.theta_dot = st_.theta_dot;
      k.G_disp = {st_.X, st_.Y};
      k.G_vel = {st_.X_dot, st_.Y_dot};
      k.G_acc = -1.0 * load;
      break;
  }
  return k;
}

void Simulation::observe_points(const Kinematics& k, const Forcing& f) {
  const Angle a = Angle::of(k.theta);
  for (std::size_t i = 0; i < opt_.points.size(); ++i) {
    // Body point relative to the CG; absolute acceleration = G'' + theta'' dRot r - theta'^2 Rot r + a_base
    const Vec2 r{opt_.points[i].x_m, opt_.points[i].y_m - model_.h};
    const double ax = k.G_acc.x + k.theta_ddot * rotate_derivative(a, r).x -
                      k.theta_dot * k.theta_dot * rotate(a, r).x + f.a_h;
    res_.peak_point_acceleration_mps2[i] = std::max(res_.peak_point_acceleration_mps2[i], std::abs(ax));
  }
}

// ------------------------------------------------------------------------------------------
// Mode changes

void Simulation::record_event(EventKind kind, Mode before, Corner pivot_before) {
  ++events_;
  if (t_ - last_event_time_ <= event_tol_) {
    ++stalled_events_;
  } else {
    stalled_events_ = 0;
  }
  last_event_time_ = t_;
  if (opt_.record_events) res_.events.push_back({t_, kind, before, st_.mode, pivot_before, st_.pivot, current_state()});
  if (events_ >= opt_.max_events && !done_) {
    res_.termination = Termination::EventCapReached;
    res_.message = "stopped after max_events = " + std::to_string(opt_.max_events) + " events at t = " +
                   number_text(clock_origin_s_ + t_) + " s; the result covers the motion up to then";
    done_ = true;
  }
  if (stalled_events_ > 1000 && !done_) fail("no progress: more than 1000 mode changes at one instant");
}

// Linearised rocking's potential is K2's, the other modes' the true one: where the body switches
// between them tilted, the difference is booked as work so that the report closes.
void Simulation::switch_potential() {
  const double gap = model_.m * model_.g * (-rotate(st_.theta, model_.corner_vector(st_.pivot)).y - model_.h) -
                     linear_potential(st_.pivot, st_.theta);
  potential_is_linear_ = !potential_is_linear_;
  res_.energy.input_j += potential_is_linear_ ? -gap : gap;
}

void Simulation::commit(const Transition& t) {
  const Mode before = st_.mode;
  const Corner pivot_before = st_.pivot;
  st_ = t.state;
  if (t.impact) book_impact(t.energy_before_j, t.energy_after_j);
  if (!t.changes_mode) return;
  mode_changed(before, pivot_before, t.kind);
  holds_ = (t.pivot_held ? kHoldPivot : 0u) | (t.lift_held ? kHoldLift : 0u);
}

// The bookkeeping of a mode change, the new mode, pivot and state already in st_.
void Simulation::mode_changed(Mode before, Corner pivot_before, EventKind kind) {
  const Mode m = st_.mode;
  const bool uplifted = m == Mode::Rock || m == Mode::SlideRock || m == Mode::Flight;
  const bool slipping = m == Mode::Slide || m == Mode::SlideRock;
  if (before == Mode::Rest && m != Mode::Rest && !left_rest_) {
    left_rest_ = true;
    res_.first_mode = m;
  }
  if (slipping && std::isnan(res_.first_slip_time_s)) res_.first_slip_time_s = t_;
  if (uplifted && std::isnan(res_.first_uplift_time_s)) {
    res_.first_uplift_time_s = t_;
    if (opt_.stop_at_first_uplift && !done_) {
      res_.termination = Termination::FirstUplift;
      res_.message = "stopped at the first uplift (stop_at_first_uplift)";
      done_ = true;
    }
  }
  holds_ = 0;
  if (potential_is_linear_ != (model_.linearized && m == Mode::Rock)) switch_potential();
  if (!quiet_) record_event(kind, before, pivot_before);
}

void Simulation::start() {
  const InitialState& in = opt_.initial;
  st_.x = in.x;
  const Segment s = segment();
  const Forcing f = s.at(t_);
  st_.mode = Mode::Rest;
  if (in.theta != 0.0 || in.theta_dot != 0.0) {
    const double dir = in.theta != 0.0 ? in.theta : in.theta_dot;
    left_rest_ = true;
    st_.mode = Mode::Rock;  // the initial mode is reported as first_mode
    commit(choose_pivot(context(), st_, dir > 0 ? Corner::Right : Corner::Left, in.theta, in.theta_dot, in.x_dot, f));
    res_.first_mode = st_.mode;
  } else {
    commit(choose_flat(context(), st_, f, in.x_dot, {}));
    if (st_.mode != Mode::Rest) left_rest_ = true;
  }
  // The initial energy is of the mode chosen (K2's potential if it rocks linearised): nothing
  // to book for the switch into it.
  potential_is_linear_ = model_.linearized && st_.mode == Mode::Rock;
  res_.energy.input_j = 0.0;
  const Kinematics k = kinematics(f);
  res_.energy.initial_j = reported_energy(k);
  observe(k, f);
}

// ------------------------------------------------------------------------------------------
// Rest and slide: closed forms (flat_modes.hpp), booked here.

void Simulation::skip_resting_samples() {
  const RestingRun r = resting_samples(model_, motion_, k_);
  if (r.last <= k_) return;  // not even the current interval: the per-interval path decides
  const auto& ts = motion_.time_s;
  res_.time_in_mode.rest += ts[r.last] - t_;
  res_.peak_abs_acceleration_mps2 = std::max(res_.peak_abs_acceleration_mps2, r.peak_abs_accel_mps2);
  for (double& p : res_.peak_point_acceleration_mps2) p = std::max(p, r.peak_abs_accel_mps2);
  t_ = ts[r.last];
  k_ = std::min(r.last, ts.size() - 2);
}

void Simulation::advance_rest(const Segment& s) {
  if (!history_.active() && t_ == s.t0 && t_ < t_record_end_) {
    const double t_before = t_;
    skip_resting_samples();
    if (t_ != t_before) return;
  }
  const RestPiece piece = rest_piece(model_, s, t_);
  const Forcing f0 = s.at(t_);
  const double t_stop = std::min(piece.t_cross, s.t1);
  emit_outputs_until(t_stop, false, [&](double t) { return s.at(t); });
  res_.time_in_mode.rest += t_stop - t_;
  res_.peak_abs_acceleration_mps2 =
      std::max({res_.peak_abs_acceleration_mps2, std::abs(f0.a_h), std::abs(s.at(t_stop).a_h)});
  for (double& p : res_.peak_point_acceleration_mps2) p = std::max({p, std::abs(f0.a_h), std::abs(s.at(t_stop).a_h)});
  t_ = t_stop;
  if (piece.t_cross == kInf || piece.t_cross > s.t1) return;
  commit(choose_flat(context(), st_, s.at(t_), 0.0, piece.violated));
}

void Simulation::advance_slide(const Segment& s) {
  if (!(s.at(t_).g_eff(model_) > 0.0)) return commit(fly_from_flat(st_, st_.x_dot));
  const Forcing f0 = s.at(t_);
  const SlidePiece p = slide_piece(model_, s, t_, st_.x, st_.x_dot, st_.sigma, motion_.has_vertical());
  emit_outputs_until(t_ + p.tau, false, [&](double t) {
    st_.x = p.x_at(t - t_ + 0.0);
    st_.x_dot = p.v_at(t - t_);
    return s.at(t);
  });
  // The input work closes the balance: W = dKE + D.
  const double x1 = p.x_at(p.tau);
  const double v1 = p.v_at(p.tau);
  res_.energy.friction_j += p.friction_j;
  res_.energy.input_j += 0.5 * model_.m * (v1 * v1 - p.v0 * p.v0) + p.friction_j;
  res_.slide_path += std::abs(x1 - p.x0);
  res_.time_in_mode.slide += p.tau;
  t_ += p.tau;
  st_.x = x1;
  st_.x_dot = p.sticks ? 0.0 : v1;
  const Forcing f1 = s.at(t_);
  // Translation only: every point of the body has the absolute acceleration -sigma mu_k g_eff.
  observe_slide(st_.x);
  const double peak = model_.mu_k * std::max(f0.g_eff(model_), f1.g_eff(model_));
  res_.peak_abs_acceleration_mps2 = std::max(res_.peak_abs_acceleration_mps2, peak);
  for (double& q : res_.peak_point_acceleration_mps2) q = std::max(q, peak);
  if (p.flies) {
    commit(fly_from_flat(st_, st_.x_dot));  // g_eff = 0 (not re-tested: round-off could keep it sliding forever)
  } else if (p.sticks) {
    commit(choose_flat(context(), st_, f1, 0.0, {}));
  }
}

// ------------------------------------------------------------------------------------------
// Integrated modes. Layouts (c, s = cos, sin theta carried as states, see Angle):
//   rock       [theta, theta', c, s, W]
//   slide-rock [theta, theta', x, x', c, s, W, D, path]
//   flight     [X, Y, theta, X', Y', theta', W, D, path]
// W, D, path are quadratures (work input, friction dissipation, slid path), not error-controlled;
// a pivot that sticks neither dissipates by friction nor slides, so rock carries W only.

void Simulation::pack(StateVec& y) const {
  y.fill(0.0);
  const Angle a = Angle::of(st_.theta);
  const double c = a.c, sn = a.s;
  switch (st_.mode) {
    case Mode::Rock: y[0] = st_.theta; y[1] = st_.theta_dot; y[2] = c; y[3] = sn; break;
    case Mode::SlideRock: y[0] = st_.theta; y[1] = st_.theta_dot; y[2] = st_.x; y[3] = st_.x_dot; y[4] = c; y[5] = sn; break;
    case Mode::Flight: y[0] = st_.X; y[1] = st_.Y; y[2] = st_.theta; y[3] = st_.X_dot; y[4] = st_.Y_dot; y[5] = st_.theta_dot; break;
    default: break;
  }
}

void Simulation::unpack(const StateVec& y) {
  switch (st_.mode) {
    case Mode::Rock: st_.theta = y[0]; st_.theta_dot = y[1]; break;
    case Mode::SlideRock: st_.theta = y[0]; st_.theta_dot = y[1]; st_.x = y[2]; st_.x_dot = y[3]; break;
    case Mode::Flight: st_.X = y[0]; st_.Y = y[1]; st_.theta = y[2]; st_.X_dot = y[3]; st_.Y_dot = y[4]; st_.theta_dot = y[5]; break;
    default: break;
  }
}

bool Simulation::derivatives(const Segment& s, double t, const StateVec& y, StateVec& dy) const {
  const Forcing f = s.at(t);
  const double m = model_.m;
  switch (st_.mode) {
    case Mode::Rock:
      return model_.linearized ? linear_rock_rhs(model_, st_.pivot, s, t, y, dy) : RockRhs(model_, st_.pivot, s)(t, y, dy);
    case Mode::SlideRock: {
      const Angle a{y[0], y[4], y[5]};
      PivotDynamics d;
      if (!slide_rock_dynamics(model_, st_.pivot, st_.sigma, a, y[1], f, d)) {
        dy.fill(std::numeric_limits<double>::quiet_NaN());  // Painleve at this state: every error NaN
        return false;
      }
      const Vec2 Gv = Vec2{y[3], 0.0} - y[1] * rotate_derivative(a, model_.corner_vector(st_.pivot));
      dy[0] = y[1];
      dy[1] = d.theta_ddot;
      dy[2] = y[3];
      dy[3] = d.pivot_acc_x;
      dy[4] = -y[5] * y[1];
      dy[5] = y[4] * y[1];
      dy[6] = -m * (f.a_h * Gv.x + f.a_v * Gv.y);
      // sigma x' rather than |x'|: equal while the mode holds, and smooth through the stick
      // event, so the dense output is exact where a step is cut there.
      dy[7] = model_.mu_k * std::max(0.0, d.contact_force.y) * st_.sigma * y[3];
      dy[8] = st_.sigma * y[3];
      return std::isfinite(dy[1]) && std::isfinite(dy[3]);
    }
    case Mode::Flight:
      dy[0] = y[3];
      dy[1] = y[4];
      dy[2] = y[5];
      dy[3] = -f.a_h;
      dy[4] = -f.g_eff(model_);
      dy[5] = 0.0;
      dy[6] = -m * (f.a_h * y[3] + f.a_v * y[4]);
      dy[7] = 0.0;
      dy[8] = 0.0;
      return true;
    default:
      return false;
  }
}

// Guard values, positive while the mode holds (docs/physics.md "Event functions"), and what
// observe() needs at the same instant; a guard that does not apply to the mode is +inf.
void Simulation::probe(const Segment& s, double t, const StateVec& y, Probe& p) const {
  if (st_.mode == Mode::Rock) {
    rock_probe(s, t, y, p);
    if (holds_ & kHoldLift) hold_lift_guard(s.at(t), p);
    return;
  }
  auto& g = p.guard;
  g.fill(kInf);
  const Forcing f = s.at(t);
  const double limit = overturn_guard_angle_;
  // p.kin's other fields are never written (a probe is all observe() needs) and stay zero.
  switch (st_.mode) {
    case Mode::SlideRock: {
      set_angle_guards(st_.pivot, overturn_guard_angle_, y, g);
      PivotDynamics d;
      slide_rock_dynamics(model_, st_.pivot, st_.sigma, Angle{y[0], y[4], y[5]}, y[1], f, d);
      g[guard_index(Guard::PivotStick)] = st_.sigma * y[3];
      g[guard_index(Guard::Lift)] = d.contact_force.y;
      p.kin.theta_ddot = d.theta_ddot;
      p.kin.G_acc = model_.inverse_mass * d.contact_force - Vec2{f.a_h, f.g_eff(model_)};
      break;
    }
    case Mode::Flight: {
      const Vec2 G{y[0], model_.h + y[1]};
      const Angle a = Angle::of(y[2]);
      g[guard_index(Guard::LandLeft)] = (G + rotate(a, model_.corner_vector(Corner::Left))).y;
      g[guard_index(Guard::LandRight)] = (G + rotate(a, model_.corner_vector(Corner::Right))).y;
      g[guard_index(Guard::Overturn)] = limit - std::abs(y[2]);
      p.kin.theta_ddot = 0.0;
      p.kin.G_acc = -1.0 * Vec2{f.a_h, f.g_eff(model_)};
      break;
    }
    default:
      p.kin.theta_ddot = 0.0;
      p.kin.G_acc = {};
      break;
  }
  const bool flight = st_.mode == Mode::Flight;
  p.kin.theta = flight ? y[2] : y[0];
  p.kin.theta_dot = flight ? y[5] : y[1];
}

void Simulation::advance_integrated(const Segment& s) {
  StepperStats stats;
  integrate(s, stats);
  res_.tolerances.steps += stats.accepted;
  res_.tolerances.rejected_steps += stats.rejected;
  res_.tolerances.rhs_evaluations += stats.rhs;
}

// The mode's start at t_: the pivot's RHS, state, derivative, guards and (Hairer's estimate)
// the first step. Also run in place after an impact that keeps the body rocking, the common
// event.
void Simulation::enter_mode(StepperStats& stats) {
  Stepper& r = run_;
  StateVec& y = r.y;
  StateVec& dy = r.dy;
  r.rock = RockRhs(model_, st_.pivot, r.s);
  r.t_x = -model_.radius[index(st_.pivot)];  // K2's lever of a_h (its work rate: linear_rock_rhs)
  pack(y);
  const bool rock_rhs = st_.mode == Mode::Rock && !model_.linearized;
  if (!(rock_rhs ? r.rock(t_, y, dy) : derivatives(r.s, t_, y, dy)))
    return fail("the equations of motion have no finite solution");
  ++stats.rhs;
  if (st_.mode == Mode::Rock) {
    rock_probe(r.s, t_, y, *r.p0);
    if (holds_ & kHoldLift) hold_lift_guard(r.s.at(t_), *r.p0);
  } else {
    probe(r.s, t_, y, *r.p0);
  }
  if (h_next_ > 0.0) return;  // the controller's proposal
  // Over the motion variables only (cos and sin are O(1) and would hide a small theta').
  const int n_motion = st_.mode == Mode::Rock ? 2 : (st_.mode == Mode::SlideRock ? 4 : 6);
  double d0 = 0.0, d1 = 0.0;
  for (int i = 0; i < n_motion; ++i) {
    const double sc = atol_ + opt_.rtol * std::abs(y[i]);
    d0 = std::max(d0, std::abs(y[i]) / sc);
    d1 = std::max(d1, std::abs(dy[i]) / sc);
  }
  h_next_ = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  // Leaving theta = 0 after an impact, that estimate sees a zero state and starts from 1e-6 s,
  // and the steps take ~6 doublings to recover. The motion's own scale there is the coming
  // lobe, 2 |theta'| / |theta''| at constant theta''. A step of 1.25 lobes usually ends just
  // past the return, so one step covers the lobe (the event scan brackets the return: the lobe
  // spans most of its 16 points); error control shortens it where needed.
  if (st_.mode != Mode::Flight && y[0] == 0.0 && dy[1] * y[1] < 0.0)
    h_next_ = std::max(h_next_, kFirstLobeSteps * std::abs(y[1] / dy[1]));
}

// One accepted step from t_, within the sample interval; its end probed into p1.
inline bool Simulation::take_step(StepperStats& stats) {
  Stepper& r = run_;
  StateVec& y = r.y;
  StateVec& dy = r.dy;
  const Segment& s = r.s;
  // A trial state of slide-rock without a solution (derivatives() leaves the derivative NaN)
  // makes the step too long, not the motion impossible: the NaN reaches dopri5_step's error norm,
  // which rejects the step and shortens it (down to the step size's underflow).
  auto rhs = [&](double t, const StateVec& yy, StateVec& d) {
    derivatives(r.s, t, yy, d);
    return true;
  };
  if (r.closed_form) {
    r.exact = LinearRocking(model_, st_.pivot, t_, s.at(t_).a_h, s.sh, y[0], y[1]);
    // At most 0.2 / p long, so that no guard can cross and recross inside it.
    double h = std::min(s.t1 - t_, 0.2 / r.exact.p);
    // Just after an impact (theta = 0) the first step is at most 1.25 of the coming lobes,
    // as for Dormand-Prince below, so that the return is bracketed by the event scan.
    if (!(r.p0->guard[guard_index(Guard::Impact)] > 0.0) && dy[1] * y[1] < 0.0)
      h = std::min(h, kFirstLobeSteps * std::abs(y[1] / dy[1]));
    t_ = h == s.t1 - t_ ? s.t1 : t_ + h;
    interpolate(t_, y);
    y[2] = std::cos(y[0]);
    y[3] = std::sin(y[0]);
    y[4] = r.exact.work_input(model_.m, r.t_x, t_);
    ++stats.accepted;
    ++stats.rhs;
    if (!derivatives(s, t_, y, dy)) {
      fail("the equations of motion have no finite solution");
      return false;
    }
  } else {
    double h = h_next_;
    // One instantiation per right-hand side: no model test inside the stages.
    auto linear_rock = [&](double t, const StateVec& yy, StateVec& d) {
      return linear_rock_rhs(model_, st_.pivot, r.s, t, yy, d);
    };
    const double h_max = s.t1 - t_;
    const bool ok =
        st_.mode != Mode::Rock ? dopri5_step<kStates, kControlled>(rhs, opt_.rtol, atol_, t_, y, dy, h, h_max, r.step, stats)
        : model_.linearized
            ? dopri5_step<kRockStates, kRockControlled, kRockChecked>(linear_rock, opt_.rtol, atol_, t_, y, dy, h, h_max, r.step, stats)
            : dopri5_step<kRockStates, kRockControlled, kRockChecked>(r.rock, opt_.rtol, atol_, t_, y, dy, h, h_max, r.step, stats);
    if (!ok) {
      unpack(y);  // a failed step leaves t_ and y unchanged
      fail("step size underflow in mode " + std::string(to_string(st_.mode)));
      return false;
    }
    if (s.t1 - t_ < 1e-14 * std::max(1.0, std::abs(t_))) t_ = s.t1;
    h_next_ = h;
  }
  if (st_.mode == Mode::Rock) {
    rock_probe(s, t_, y, *r.p1);
  } else {
    probe(s, t_, y, *r.p1);
  }
  if (holds_ != 0) update_holds(s.at(t_), *r.p1);
  return true;
}

// The earliest guard crossing in (t_start, t_]. Most steps end with every guard positive, or
// theta' still turned back (a turn counts only away -> back): one test of all of them first,
// inline; the location itself (event_locator.hpp) runs only when that finds one due.
inline Crossing Simulation::earliest_crossing(double t_start) {
  const Stepper& r = run_;
  constexpr int kTurn = guard_index(Guard::Turn);
  double lowest = r.p0->guard[kTurn] > 0.0 ? r.p1->guard[kTurn] : kInf;
  for (int i = 0; i < kTurn; ++i) lowest = std::min(lowest, r.p1->guard[static_cast<std::size_t>(i)]);
  if (!(lowest <= 0.0)) return {};
  return locate_crossing(t_start);
}

// The guards due on the step, located (find_earliest_crossing) with this mode's exclusions.
Crossing Simulation::locate_crossing(double t_start) {
  Stepper& r = run_;
  const bool rock_polynomials = !r.closed_form && st_.mode != Mode::Flight;
  auto eligible = [&](int i, double ga, double g_end) {
    const Guard g = static_cast<Guard>(i);
    if (kGuardTable[static_cast<std::size_t>(i)].from_positive_only) {
      if (!(ga > 0.0)) return false;  // only away -> back
      // A turning point is located only for the largest |theta|: most lobes (a Zeno
      // sequence's) cannot exceed the maximum so far, and locating them costs a root each.
      const double bound = r.closed_form || st_.mode != Mode::Rock ? kInf : r.step.bound(0);
      if (bound <= res_.max_abs_theta && bound <= res_.max_theta_over_alpha * model_.alpha[index(st_.pivot)])
        return false;
    }
    if (g == Guard::PivotSlip && (holds_ & kHoldPivot)) return false;
    // A guard that starts at zero and stays within round-off of it (a grazing start, e.g. a
    // corner that has just lifted off with zero normal velocity and acceleration) is not an
    // event: only a clear move out of the mode is. Just after an impact theta = 0 with theta'
    // into the mode: that start is not grazing.
    const bool entering = g == Guard::Impact && side(st_.pivot) * r.p0->kin.theta_dot > 0.0;
    return ga > 0.0 || entering || !(g_end > -guard_floor(g, model_, atol_));
  };
  // theta and theta' of rock and slide-rock are components of the dense output: quartics in
  // s = (t - t_start) / h, scanned and solved as such; the other guards need a probe.
  auto polynomial = [&](int i, std::array<double, 5>& poly) {
    const int component = kGuardTable[static_cast<std::size_t>(i)].dense_component;
    if (component < 0 || !rock_polynomials) return false;
    poly = r.step.component_polynomial(component, side(st_.pivot));
    return true;
  };
  auto guard_at = [&](int i, double t) {
    StateVec yy{};
    interpolate(t, yy);
    probe(r.s, t, yy, r.pm);
    return r.pm.guard[static_cast<std::size_t>(i)];
  };
  const StepSpan span{t_start, t_, r.step.t0, r.step.h};
  return find_earliest_crossing(r.p0->guard, r.p1->guard, span, event_tol_, eligible, polynomial, guard_at);
}

// Moves the run from the step's start to t_stop (<= t_, the step's end): the state there
// (the dense output still holds the whole step), the outputs, quadratures and time in mode up
// to it, and the observation at it.
inline void Simulation::commit_to(double t_start, double t_stop) {
  Stepper& r = run_;
  StateVec& y_stop = r.y;
  const int n = state_size(), nc = controlled_size();
  if (t_stop < t_) {
    interpolate(t_stop, y_stop);
    if (r.closed_form) y_stop[4] = r.exact.work_input(model_.m, r.t_x, t_stop);
    probe(r.s, t_stop, y_stop, *r.p1);
  }
  emit_outputs_until(t_stop, false, [&](double t) {
    StateVec yy{};
    interpolate(t, yy);
    unpack(yy);
    return r.s.at(t);
  });
  // Quadratures: work input, then (slide-rock, flight) friction and slid path.
  for (int i = nc; i < n; ++i) {
    double& total = i == nc ? res_.energy.input_j : (i == nc + 1 ? res_.energy.friction_j : res_.slide_path);
    total += y_stop[i];
    y_stop[i] = 0.0;
  }
  const double dt_mode = t_stop - t_start;
  if (st_.mode == Mode::Rock) res_.time_in_mode.rock += dt_mode;
  if (st_.mode == Mode::SlideRock) res_.time_in_mode.slide_rock += dt_mode;
  if (st_.mode == Mode::Flight) res_.time_in_mode.flight += dt_mode;
  t_ = t_stop;
  unpack(y_stop);
  observe(r.p1->kin, r.s.at(t_));
}

// The mode-changing events. A rocking impact that keeps the body rocking (about the other
// corner, at the same instant, not a Zeno end) returns RocksOn: the state layout is the same,
// so integrate() goes on with the new pivot rather than returning to run() and back.
Simulation::AfterEvent Simulation::handle_event(Guard event, const Forcing& f) {
  h_next_ = 0.0;  // a new mode starts with a fresh step estimate
  switch (event) {
    case Guard::Impact: {
      const double t_impact = t_;
      st_.theta = 0.0;
      const Mode before = st_.mode;
      rocking_impact(st_.theta_dot, st_.mode == Mode::SlideRock ? st_.x_dot : 0.0, f);
      const bool rocks_on = !done_ && before == Mode::Rock && st_.mode == Mode::Rock && t_ == t_impact;
      return rocks_on ? AfterEvent::RocksOn : AfterEvent::ModeEnded;
    }
    case Guard::Overturn: {
      res_.overturned = true;
      if (std::isnan(res_.overturn_time_s)) res_.overturn_time_s = t_;
      record_event(EventKind::Overturn, st_.mode, st_.pivot);
      overturn_guard_angle_ = kInf;
      if (opt_.stop_on_overturn || opt_.overturn_angle_rad >= std::numbers::pi / 2 - 1e-12) {
        res_.termination = Termination::Overturned;
        res_.message = "overturned: |theta| reached " + number_text(opt_.overturn_angle_rad) + " rad";
        done_ = true;
      }
      break;
    }
    case Guard::Lift:
      // K2's N reaching zero is checked against flight (leave_pivot); a held lift-off's guard
      // reaching zero is flight becoming consistent.
      commit(model_.linearized && st_.mode == Mode::Rock && !(holds_ & kHoldLift)
                 ? leave_pivot(context(), st_, st_.pivot, f, EventKind::PivotStick)
                 : lift_off(model_, st_, st_.pivot));
      break;
    case Guard::PivotSlip: commit(pivot_starts_slipping(context(), st_, f)); break;
    case Guard::PivotStick: commit(choose_pivot(context(), st_, st_.pivot, st_.theta, st_.theta_dot, 0.0, f)); break;
    case Guard::LandLeft:
    case Guard::LandRight: landing(event == Guard::LandLeft ? Corner::Left : Corner::Right, f); break;
    default: break;
  }
  return AfterEvent::ModeEnded;
}

void Simulation::integrate(Segment s, StepperStats& stats) {
  Stepper& r = run_;
  r.s = s;
  r.p0 = &r.probe_a;
  r.p1 = &r.probe_b;
  enter_mode(stats);
  if (done_) return;
  // A guard that starts at zero (e.g. theta = 0 just after an impact) is treated as positive:
  // the body is moving into the mode, and a return is found by scanning inside the step.
  // Linearised rocking without vertical motion is advanced in closed form: one exact step per
  // sample interval (at most 0.2 / p long).
  r.closed_form = st_.mode == Mode::Rock && model_.linearized && !motion_.has_vertical();
  while (!done_) {
    if (!(t_ < r.s.t1)) {
      // The next sample interval, with the same state, derivative and guards; at the record's
      // end the forcing may jump, and the caller starts afresh.
      if (r.s.t1 >= t_record_end_) break;
      r.s = segment();
      if (st_.mode == Mode::Rock) r.rock = RockRhs(model_, st_.pivot, r.s);
    }
    const double t_start = t_;
    if (!take_step(stats)) return;
    const Crossing event = earliest_crossing(t_start);
    commit_to(t_start, std::min(event.t, t_));
    if (event.guard == guard_index(Guard::Turn)) {
      // A turning point of theta (max |theta|), not a mode change: resume from there.
      derivatives(r.s, t_, r.y, r.dy);
      std::swap(r.p0, r.p1);
      r.p0->guard[guard_index(Guard::Turn)] = 0.0;
      continue;
    }
    if (event.guard < 0) {
      std::swap(r.p0, r.p1);
      continue;
    }
    if (handle_event(static_cast<Guard>(event.guard), r.s.at(t_)) == AfterEvent::ModeEnded) return;
    if (!(t_ < r.s.t1)) {
      if (r.s.t1 >= t_record_end_) return;
      r.s = segment();
    }
    enter_mode(stats);
  }
}

// Impact of the rotating body on its other corner at theta = 0 (seed eq. 2.1-2.3): from a
// sticking pivot the angular velocity scales by e while the impulse stays in the friction cone,
// else the new pivot slips (impact_maps.hpp); from a slipping one the new corner's impact is
// plastic with friction. A sequence that would end within zeno_tail_s is summed analytically and
// ends at its accumulation point (zeno_decision).
void Simulation::rocking_impact(double theta_dot_before, double slip_velocity, const Forcing& f) {
  const Corner old_pivot = st_.pivot;
  const Corner c = other(old_pivot);
  // theta = 0 before and after: the CG is at the same height, so the impact takes kinetic energy
  // only; about a sticking pivot that is I_O theta'^2 / 2.
  double E_before = 0.5 * model_.inertia_corner[index(old_pivot)] * theta_dot_before * theta_dot_before;
  ++res_.impacts;
  RockingImpact after;
  if (slip_velocity == 0.0) {
    after = detail::rocking_impact(model_, old_pivot, theta_dot_before);
    if (std::abs(after.slip_velocity) < 1e-12) after.slip_velocity = 0.0;
  } else {
    const Vec2 Gv = kinematics(f, false).G_vel;
    E_before = mechanical_energy(model_, {}, Gv, theta_dot_before);
    after = rocking_impact_from_slip(model_, old_pivot, Gv, theta_dot_before);
  }
  const double omega = after.theta_dot;
  slip_velocity = after.slip_velocity;
  st_.pivot = c;
  // The kinetic energy after the impact about the new pivot.
  auto energy_after = [&](double w) {
    if (slip_velocity == 0.0) return 0.5 * model_.inertia_corner[index(c)] * w * w;
    const Vec2 Gv = Vec2{slip_velocity, 0.0} - w * rotate_derivative(0.0, model_.corner_vector(c));
    return mechanical_energy(model_, {}, Gv, w);
  };
  const ZenoDecision zeno =
      zeno_decision(model_, c, omega, slip_velocity, f, atol_, event_tol_, opt_.zeno_tail_s);
  if (zeno.ends) {
    // About a slipping pivot it ends flat moving with the CG: the corner's slip velocity less
    // the rotation's part (keeping the corner's would add energy).
    if (slip_velocity != 0.0) {
      slip_velocity -= omega * rotate_derivative(0.0, model_.corner_vector(c)).x;
      if (std::abs(slip_velocity) < 1e-12) slip_velocity = 0.0;
    }
    book_impact(E_before, energy_after(0.0));
    const double t_end = std::min(t_ + zeno.tail_s, t_final_);
    res_.time_in_mode.rock += t_end - t_;
    t_ = t_end;
    st_.theta_dot = 0.0;
    st_.x_dot = slip_velocity;
    st_.mode = Mode::Rock;
    record_event(EventKind::ZenoRest, Mode::Rock, old_pivot);
    const Segment s = segment();
    commit(choose_flat(context(), st_, s.at(t_), slip_velocity, {}));
    return;
  }
  book_impact(E_before, energy_after(omega));
  st_.theta_dot = omega;
  const Mode before_mode = st_.mode;
  quiet_ = true;  // one event for the impact, with the mode it leads to
  if (omega == 0.0) {
    commit(choose_flat(context(), st_, f, slip_velocity, {}));
  } else {
    commit(choose_pivot(context(), st_, c, 0.0, omega, slip_velocity, f, &zeno.sticking));
  }
  quiet_ = false;
  record_event(EventKind::Impact, before_mode, old_pivot);
}

// Landing from flight on corner c (landing_impact), then the contact mode it lands in.
void Simulation::landing(Corner c, const Forcing& f) {
  const Kinematics before = kinematics(f);
  const double E_before = mechanical_energy(model_, before.G_disp, before.G_vel, before.theta_dot);
  ++res_.impacts;
  const LandingImpact after =
      landing_impact(model_, c, st_.theta, st_.X, st_.Y, {st_.X_dot, st_.Y_dot}, st_.theta_dot);
  if (after.flat) {
    book_impact(E_before, mechanical_energy(model_, before.G_disp, after.G_vel, 0.0));
    st_.x = after.x;
    st_.pivot = c;
    st_.mode = Mode::Rock;
    record_event(EventKind::Landing, Mode::Flight, c);
    if (!done_) commit(choose_flat(context(), st_, f, after.slip_velocity, {}));
    return;
  }
  st_.theta_dot = after.theta_dot;
  st_.X_dot = after.G_vel.x;
  st_.Y_dot = after.G_vel.y;
  book_impact(E_before, mechanical_energy(model_, before.G_disp, after.G_vel, after.theta_dot));
  st_.x = after.x;
  st_.pivot = c;
  st_.mode = Mode::Rock;
  record_event(EventKind::Landing, Mode::Flight, c);
  if (done_) return;
  commit(choose_pivot(context(), st_, c, st_.theta, st_.theta_dot, after.slip_velocity, f));
}

SimulationResult Simulation::run() {
  start();
  while (!done_ && t_ < t_final_) {
    if (t_ >= t_record_end_ && st_.mode == Mode::Rest) break;  // nothing moves it any more
    const Segment s = segment();
    switch (st_.mode) {
      case Mode::Rest: advance_rest(s); break;
      case Mode::Slide: advance_slide(s); break;
      default: advance_integrated(s); break;
    }
  }
  const Segment s = segment();
  const Forcing f = s.at(t_);
  const Kinematics k = kinematics(f);
  emit_outputs_until(t_, true, [&](double) { return f; });
  res_.end_time_s = t_;
  res_.final_state = current_state();
  res_.final_mode = st_.mode;
  res_.residual_slide = res_.final_state.x;
  res_.energy.final_j = reported_energy(k);
  const EnergyReport& e = res_.energy;
  res_.energy.balance_error_j = e.initial_j + e.input_j - e.friction_j - e.impact_j - e.final_j;
  if (!done_ && res_.message.empty()) res_.message = "reached the end of the motion";
  return std::move(res_);
}

}  // namespace

namespace {

// The history rows of a run from 0, put back on the record's clock on their way to `to`.
class ClockShiftSink final : public HistorySink {
 public:
  ClockShiftSink(HistorySink& to, double t0) : to_(to), t0_(t0) {}
  void columns(const std::vector<std::string>& names) override { to_.columns(names); }
  void row(std::span<const double> values) override {
    row_.assign(values.begin(), values.end());
    row_[0] += t0_;  // "t" is the first column
    to_.row(row_);
  }

 private:
  HistorySink& to_;
  double t0_;
  std::vector<double> row_;
};

// A record on a late clock (a data logger's Unix time, t0 = 1.7e9 s) is run from 0: absolute
// times there keep only ~1e-7 s, which step control and event location cannot live with, and
// the result would depend on where the clock started. Its times go back on the record's clock.
SimulationResult run_from_zero(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
                               const SimulationOptions& options, HistorySink* sink) {
  validate(body);
  validate(surface);
  validate(motion);
  validate(options);
  const double t0 = motion.start_time();
  if (t0 == 0.0) return Simulation(body, surface, motion, options, sink, 0.0).run();
  GroundMotion shifted = motion;
  for (double& t : shifted.time_s) t -= t0;
  std::optional<ClockShiftSink> shifted_sink;
  if (sink) shifted_sink.emplace(*sink, t0);
  SimulationResult r = Simulation(body, surface, shifted, options, sink ? &*shifted_sink : nullptr, t0).run();
  for (double* t : {&r.overturn_time_s, &r.first_slip_time_s, &r.first_uplift_time_s, &r.end_time_s}) *t += t0;
  for (Event& e : r.events) e.time_s += t0;
  if (!r.history.columns.empty()) {
    for (double& t : r.history.columns[0]) t += t0;
  }
  return r;
}

}  // namespace

SimulationResult simulate(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
                          const SimulationOptions& options) {
  return run_from_zero(body, surface, motion, options, nullptr);
}

SimulationResult simulate(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
                          const SimulationOptions& options, HistorySink& sink) {
  return run_from_zero(body, surface, motion, options, &sink);
}

}  // namespace plinth

namespace plinth {

MotionPeaks motion_peaks(const GroundMotion& motion) {
  MotionPeaks p;
  for (double a : motion.accel_h_mps2) p.max_abs_accel_h_mps2 = std::max(p.max_abs_accel_h_mps2, std::abs(a));
  for (double a : motion.accel_v_mps2) p.min_accel_v_mps2 = std::min(p.min_accel_v_mps2, a);
  return p;
}

bool stays_at_rest(const MotionPeaks& peaks, const RigidBody& body, const Surface& surface, double gravity_mps2) {
  const double g_eff = gravity_mps2 + std::min(0.0, peaks.min_accel_v_mps2);
  if (!(g_eff > 0.0)) return false;
  const double a = peaks.max_abs_accel_h_mps2;
  const double h = body.cg_height_m;
  return a <= surface.mu_s * g_eff && a * h <= g_eff * body.half_width_left_m &&
         a * h <= g_eff * body.half_width_right_m;
}

}  // namespace plinth

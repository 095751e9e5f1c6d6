// The event-driven simulator: a mode machine (rest, slide, rock, slide-rock, flight) over
// piecewise-linear ground motion. Rest and slide are advanced in closed form sample by sample;
// rock, slide-rock and flight with Dormand-Prince 5(4), events located on its dense output.
// docs/physics.md holds the equations, the transition table and the event functions.

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "dopri5.hpp"
#include "dynamics.hpp"
#include "impact_maps.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth {

const char* to_string(Mode m) {
  switch (m) {
    case Mode::Rest: return "rest";
    case Mode::Slide: return "slide";
    case Mode::Rock: return "rock";
    case Mode::SlideRock: return "slide_rock";
    case Mode::Flight: return "flight";
  }
  return "?";
}

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::Slip: return "slip";
    case EventKind::Stick: return "stick";
    case EventKind::Reverse: return "reverse";
    case EventKind::Uplift: return "uplift";
    case EventKind::Impact: return "impact";
    case EventKind::Landing: return "landing";
    case EventKind::Liftoff: return "liftoff";
    case EventKind::PivotSlip: return "pivot_slip";
    case EventKind::PivotStick: return "pivot_stick";
    case EventKind::Overturn: return "overturn";
    case EventKind::ZenoRest: return "zeno_rest";
    case EventKind::EndOfMotion: return "end_of_motion";
  }
  return "?";
}

const char* to_string(Termination t) {
  switch (t) {
    case Termination::EndOfMotion: return "end_of_motion";
    case Termination::Overturned: return "overturned";
    case Termination::FirstUplift: return "first_uplift";
    case Termination::EventCapReached: return "event_cap_reached";
    case Termination::NumericalFailure: return "numerical_failure";
  }
  return "?";
}

namespace {
// A number in messages: the shortest decimal that reads back as the same double (std::to_string
// printed 1e300 with 300 digits, and 1.7e9 s with six decimals that mean nothing).
std::string shortest(double v) {
  std::array<char, 32> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v).ptr;
  return std::string(buffer.data(), end);
}
}  // namespace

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
  require(std::isfinite(o.rtol) && o.rtol > 0 && o.rtol < 1,
          [&] { return "rtol must be in (0, 1), got " + shortest(o.rtol); });
  require(!o.atol || (std::isfinite(*o.atol) && *o.atol > 0),
          [&] { return "atol must be positive, got " + shortest(*o.atol); });
  require(!o.event_tol_s || (std::isfinite(*o.event_tol_s) && *o.event_tol_s > 0), "event_tol must be positive");
  require(o.max_events > 0, "max_events must be positive");
  require(std::isfinite(o.gravity_mps2) && o.gravity_mps2 > 0, "gravity must be positive");
  require(std::isfinite(o.overturn_angle_rad) && o.overturn_angle_rad > 0 &&
              o.overturn_angle_rad <= std::numbers::pi / 2,
          "overturn_angle must be in (0, pi/2]");
  require(std::isfinite(o.after_motion_s) && o.after_motion_s >= 0, "after_motion must be >= 0");
  require(std::isfinite(o.zeno_tail_s) && o.zeno_tail_s >= 0, "zeno_tail must be >= 0");
  require(std::isfinite(o.history_dt_s) && o.history_dt_s >= 0, "history_dt must be >= 0");
  const InitialState& i = o.initial;
  require(std::isfinite(i.theta) && std::abs(i.theta) < std::numbers::pi / 2,
          "initial.theta must be finite with |theta| < pi/2");
  require(std::isfinite(i.theta_dot) && std::isfinite(i.x) && std::isfinite(i.x_dot),
          "initial state must be finite");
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

int sign_of(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

// The forcing on one sample interval: linear in t, exact for the piecewise-linear record.
struct Segment {
  double t0 = 0.0, t1 = 0.0;
  double ah0 = 0.0, sh = 0.0, av0 = 0.0, sv = 0.0;
  Forcing at(double t) const { return {ah0 + sh * (t - t0), av0 + sv * (t - t0)}; }
};

// Rock's right-hand side on one sample interval, nonlinear model. With t_c = dRot(theta) r_c,
// theta'' = (m / I_O) t_c . (a_h, g_eff) and the work rate m theta' t_c . (a_h, a_v) are
//   theta'' = A c + B s,   W' = theta' (C c + D s),   c, s = cos, sin theta,
// where A ... D are linear in t because the forcing is: set once per interval, they leave a
// stage two products and a sum for theta'' (the integrator's inner loop).
struct RockRhs {
  double t0 = 0.0, A0 = 0.0, A1 = 0.0, B0 = 0.0, B1 = 0.0, C0 = 0.0, C1 = 0.0, D0 = 0.0, D1 = 0.0;
  RockRhs(const Model& model, Corner pivot, const Segment& s) : t0(s.t0) {
    const Vec2 r = model.corner_vector(pivot);
    const double k = model.m_over_inertia_corner[index(pivot)], g0 = model.g + s.av0;
    A0 = k * (r.y * s.ah0 - r.x * g0);
    A1 = k * (r.y * s.sh - r.x * s.sv);
    B0 = -k * (r.x * s.ah0 + r.y * g0);
    B1 = -k * (r.x * s.sh + r.y * s.sv);
    C0 = model.m * (r.y * s.ah0 - r.x * s.av0);
    C1 = model.m * (r.y * s.sh - r.x * s.sv);
    D0 = -model.m * (r.x * s.ah0 + r.y * s.av0);
    D1 = -model.m * (r.x * s.sh + r.y * s.sv);
  }
  // y = [theta, theta', c, s | W]. Always true: a non-finite theta'' (an overflow) reaches
  // dopri5_step's error norm, which rejects the step.
  bool operator()(double t, const StateVec& y, StateVec& dy) const {
    const double tau = t - t0;
    dy[0] = y[1];
    dy[1] = (A0 + A1 * tau) * y[2] + (B0 + B1 * tau) * y[3];
    dy[2] = -y[3] * y[1];
    dy[3] = y[2] * y[1];
    dy[4] = y[1] * ((C0 + C1 * tau) * y[2] + (D0 + D1 * tau) * y[3]);
    return true;
  }
};

// Quadrature components appended to every integrated state.
struct Quadrature {
  double work_in = 0.0, friction = 0.0, path = 0.0;
};

// Integrated states: rock [theta, theta', cos, sin | work]; slide-rock [theta, theta', x, x',
// cos, sin | work, friction, path]; flight [X, Y, theta, X', Y', theta' | work, 0, 0]. The
// components after the controlled ones are quadratures.
// Rock's error norm is over theta and theta': cos and sin follow theta, and their scaled local
// error stayed within 1 % of theta's (at most 1.007 times it, on every rock_robust and rock step
// with an error above 1e-3 of the tolerance); leaving them out is 3.6 % of a rocking simulation.
constexpr int kRockStates = 5, kRockControlled = 4, kRockChecked = 2;
constexpr int kStates = 9, kControlled = 6;
static_assert(kStates <= kMaxState);
// Illinois iterations of one event location: it converges superlinearly, so this is a hang
// guard (a bracket of a whole step shrinks to 1e-300 of it in far fewer).
constexpr int kMaxLocatorIterations = 200;
// The first step after an impact, in units of |theta' / theta''|: 1.25 lobes of 2 |theta'/theta''|.
constexpr double kFirstLobeSteps = 2.5;

// Events of the integrated modes, each a function that is positive while the mode holds.
enum class Guard { Impact, Overturn, Lift, PivotSlip, PivotStick, LandLeft, LandRight, Turn, Count };
constexpr int kGuards = static_cast<int>(Guard::Count);

struct Flags {
  bool uplift_right = false;  // rotation about the right corner is demanded (N_L < 0)
  bool uplift_left = false;
  int slip = 0;  // slip demanded in this direction (+1: +x relative to the base), 0: none
};

class Simulation {
 public:
  Simulation(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
             const SimulationOptions& options)
      : model_(make_model(body, surface, options)), motion_(motion), opt_(options) {
    t_ = motion.start_time();
    t_record_end_ = motion.end_time();
    t_final_ = t_record_end_ + options.after_motion_s;
    history_dt_ = options.history_dt_s > 0 ? options.history_dt_s : motion.time_s[1] - motion.time_s[0];
    next_output_ = t_;
    res_.tolerances = {options.rtol, atol_, event_tol_, options.zeno_tail_s,
                       options.rocking, 0, 0, 0};
    res_.peak_point_acceleration_mps2.assign(options.points.size(), 0.0);
    if (!options.histories.empty()) setup_history();
  }

  SimulationResult run();

 private:
  // --- state ---------------------------------------------------------------------------
  Model model_;
  const GroundMotion& motion_;
  const SimulationOptions& opt_;
  const double atol_ = effective_atol(opt_), event_tol_ = effective_event_tol(opt_);
  SimulationResult res_;

  double t_ = 0.0, t_record_end_ = 0.0, t_final_ = 0.0;
  std::size_t k_ = 0;  // current sample interval
  Mode mode_ = Mode::Rest;
  Corner pivot_ = Corner::Right;
  int sigma_ = 0;  // slip direction in slide and slide-rock
  // Mechanical state: flat modes use x_, xd_; pivot modes theta_, thetad_, x_ (pivot slide)
  // and xd_ (pivot slip velocity); flight uses X_, Y_, Xd_, Yd_ and theta_, thetad_.
  double x_ = 0.0, xd_ = 0.0, theta_ = 0.0, thetad_ = 0.0;
  double X_ = 0.0, Y_ = 0.0, Xd_ = 0.0, Yd_ = 0.0;
  double h_next_ = 0.0;
  bool done_ = false;
  int events_ = 0, stalled_events_ = 0;
  double last_event_time_ = -kInf;
  bool left_rest_ = false;
  bool quiet_ = false;  // set_mode records no event (the caller records one)
  bool pivot_held_ = false;  // Painleve: the pivot-slip guard is suspended while negative
  bool potential_is_linear_ = false;  // the energy report's potential is K2's (set_mode)
  // The overturn guard's angle: +inf once it has overturned and the run goes on (reported once).
  double overturn_guard_angle_ = opt_.overturn_angle_rad;

  double history_dt_ = 0.0, next_output_ = 0.0;
  std::size_t output_index_ = 0;

  // --- motion --------------------------------------------------------------------------
  Segment segment() {
    const auto& ts = motion_.time_s;
    if (t_ >= t_record_end_) return {t_record_end_, t_final_, 0, 0, 0, 0};
    while (k_ + 2 < ts.size() && ts[k_ + 1] <= t_) ++k_;
    const double dt = ts[k_ + 1] - ts[k_];
    const auto& ah = motion_.accel_h_mps2;
    Segment s{ts[k_], ts[k_ + 1], ah[k_], (ah[k_ + 1] - ah[k_]) / dt, 0, 0};
    if (motion_.has_vertical()) {
      const auto& av = motion_.accel_v_mps2;
      s.av0 = av[k_];
      s.sv = (av[k_ + 1] - av[k_]) / dt;
    }
    return s;
  }

  // --- bookkeeping ---------------------------------------------------------------------
  void set_mode(Mode m, Corner pivot, int sigma, EventKind kind);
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
    res_.message = why + " at t = " + shortest(t_) + " s";
    done_ = true;
  }
  State current_state() const;
  // The mechanical energy of the report: while rocking linearised, with K2's potential.
  double reported_energy(const Kinematics& k) const {
    if (!potential_is_linear_) return mechanical_energy(model_, k.G_disp, k.G_vel, k.theta_dot);
    return mechanical_energy(model_, {}, k.G_vel, k.theta_dot) + linear_potential(pivot_, theta_);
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
    if (mode_ != Mode::Rock) observe_slide(slide_x());  // a sticking pivot does not slide
    res_.peak_abs_acceleration_mps2 = std::max(res_.peak_abs_acceleration_mps2, std::abs(k.G_acc.x + f.a_h));
    if (!opt_.points.empty()) observe_points(k, f);
  }
  void observe_points(const Kinematics& k, const Forcing& f);  // peak accelerations of options.points
  void setup_history();
  void emit_outputs_until(double t_end, bool inclusive, const auto& state_at);
  void write_row(double t, const Kinematics& k, const Forcing& f);
  double slide_x() const;
  void observe_slide(double x);

  // --- modes ---------------------------------------------------------------------------
  void start();
  void choose_flat(const Forcing& f, double slip_velocity, Flags flags);
  // `sticking`, when given, is rock_dynamics(c, theta, theta_dot, f), already computed.
  void choose_pivot(Corner c, double theta, double theta_dot, double slip_velocity, const Forcing& f,
                    const PivotDynamics* sticking = nullptr);
  void advance_rest(const Segment& s);
  void skip_resting_samples();
  void advance_slide(const Segment& s);
  void advance_integrated(const Segment& s);
  // Integrates from t_ over `s` and the sample intervals after it until an event that changes the
  // mode (a rocking impact that keeps it rocking is handled inside), the end of the record or done_.
  void integrate(Segment s, StepperStats& stats);
  void rocking_impact(double theta_dot_before, double slip_velocity, const Forcing& f);
  void landing(Corner c, const Forcing& f);
  void lift_off(Corner c);
  void fly_from_flat(double slip_velocity);
  void hold_pivot(Corner c, EventKind kind);
  void tangential_impact(Corner c, const Forcing& f);
  void corner_impact(Corner c, double theta, Vec2& G_vel, double& theta_dot) const;
  int consistent_slip_direction(Corner c, double needed_friction, const Forcing& f) const;

  // Integrated-mode state packing.
  struct Probe {
    std::array<double, kGuards> guard{};
    Kinematics kin;  // theta, theta', theta'' and the CG acceleration
  };
  int state_size() const;
  int controlled_size() const;  // the motion variables; the rest are quadratures
  void pack(StateVec& y) const;
  void unpack(const StateVec& y);
  bool derivatives(const Segment& s, double t, const StateVec& y, StateVec& dy) const;
  // The rock case of derivatives() for the linearised model (the nonlinear one is RockRhs).
  bool linear_rock_derivatives(const Segment& s, double t, const StateVec& y, StateVec& dy) const {
    const Forcing f = s.at(t);
    dy[0] = y[1];
    dy[1] = rock_theta_ddot(model_, pivot_, Angle{y[0], y[2], y[3]}, Vec2{}, f);  // K2 reads no t_c
    dy[2] = -y[3] * y[1];
    dy[3] = y[2] * y[1];
    // The work rate of K2's own forcing, theta' Q with Q = -m R_c (a_h + s_c a_v (alpha_c - s_c
    // theta)): with K2's potential (linear_potential) the energy then balances exactly.
    const int i = index(pivot_), sd = side(pivot_);
    dy[4] = -y[1] * model_.m * model_.radius[i] * (f.a_h + sd * f.a_v * (model_.alpha[i] - sd * y[0]));
    return std::isfinite(dy[1]);
  }
  void probe(const Segment& s, double t, const StateVec& y, Probe& p) const;
  // Impact, Overturn and Turn of rock and slide-rock; Impact and Turn are also evaluated alone in
  // integrate()'s root finder.
  void set_angle_guards(const StateVec& y, std::array<double, kGuards>& g) const {
    const int sd = side(pivot_);
    g[static_cast<int>(Guard::Impact)] = sd * y[0];
    g[static_cast<int>(Guard::Overturn)] = overturn_guard_angle_ - sd * y[0];
    g[static_cast<int>(Guard::Turn)] = sd * y[1];  // moving away from theta = 0
  }
  // The rock case of probe(), inline where it runs at every step end or mode start. (probe()
  // itself inline for rock cost 3.6 % more instructions: it inlines at every probe site.)
  void rock_probe(const Segment& s, double t, const StateVec& y, Probe& p) const {
    auto& g = p.guard;
    const Forcing f = s.at(t);
    set_angle_guards(y, g);
    const PivotDynamics d = rock_dynamics(model_, pivot_, Angle{y[0], y[2], y[3]}, y[1], f);
    g[static_cast<int>(Guard::PivotSlip)] = model_.mu_s * d.contact_force.y - std::abs(d.contact_force.x);
    g[static_cast<int>(Guard::Lift)] = d.contact_force.y;
    for (Guard other : {Guard::PivotStick, Guard::LandLeft, Guard::LandRight}) g[static_cast<int>(other)] = kInf;
    // p.kin's other fields are never written (a probe is all observe() needs) and stay zero.
    p.kin.theta = y[0];
    p.kin.theta_dot = y[1];
    p.kin.theta_ddot = d.theta_ddot;
    p.kin.G_acc = model_.inverse_mass * d.contact_force - Vec2{f.a_h, f.g_eff(model_)};
  }
  double guard_floor(Guard g) const;
  // The integrator's working storage: integrate() runs a mode from its start to a mode change or
  // the record's end (across samples the state, derivative and guards carry over in it), and kept
  // here it is not re-initialised at every call.
  struct Carry {
    StateVec y{}, dy{};
    Probe p0;
    DenseStep step;  // scratch, kept here to avoid re-initialising it every sample
    Probe p1, pm;
  } carry_;
};

// ------------------------------------------------------------------------------------------

State Simulation::current_state() const {
  State s;
  if (mode_ == Mode::Flight) {
    const Corner c = theta_ >= 0 ? Corner::Right : Corner::Left;
    const Vec2 r = model_.corner_vector(c);
    const Vec2 P = Vec2{X_, model_.h + Y_} + rotate(theta_, r);
    const Vec2 Pd = Vec2{Xd_, Yd_} + thetad_ * rotate_derivative(theta_, r);
    s.x = P.x - r.x;
    s.x_dot = Pd.x;
    s.y = P.y;
    s.y_dot = Pd.y;
  } else {
    s.x = x_;
    s.x_dot = xd_;
  }
  s.theta = theta_;
  s.theta_dot = thetad_;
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
  switch (mode_) {
    case Mode::Rest: {
      const FlatForces ff = rest_forces(model_, f);
      k.G_disp = {x_, 0.0};
      k.normal_force = ff.normal_left + ff.normal_right;
      k.friction_force = ff.friction;
      break;
    }
    case Mode::Slide: {
      const FlatForces ff = slide_forces(model_, f, sigma_);
      k.G_disp = {x_, 0.0};
      k.G_vel = {xd_, 0.0};
      k.G_acc = {slide_acceleration(model_, f, sigma_), 0.0};
      k.normal_force = ff.normal_left + ff.normal_right;
      k.friction_force = ff.friction;
      k.slip_velocity = xd_;
      break;
    }
    case Mode::Rock:
    case Mode::SlideRock: {
      const Vec2 r = model_.corner_vector(pivot_);
      const Vec2 P{x_ + r.x, 0.0};
      const Angle a = Angle::of(theta_);
      k.theta = theta_;
      k.theta_dot = thetad_;
      k.G_disp = P - rotate(a, r) - Vec2{0.0, model_.h};
      const Vec2 t = rotate_derivative(a, r);
      if (mode_ == Mode::Rock) {
        k.G_vel = -thetad_ * t;
      } else {
        k.G_vel = Vec2{xd_, 0.0} - thetad_ * t;
        k.slip_velocity = xd_;
      }
      if (!forces) break;
      PivotDynamics d;
      if (mode_ == Mode::Rock) {
        d = rock_dynamics(model_, pivot_, a, thetad_, f);
      } else {
        slide_rock_dynamics(model_, pivot_, sigma_, a, thetad_, f, d);
      }
      k.theta_ddot = d.theta_ddot;
      k.G_acc = model_.inverse_mass * d.contact_force - load;
      k.normal_force = d.contact_force.y;
      k.friction_force = d.contact_force.x;
      break;
    }
    case Mode::Flight:
      k.theta = theta_;
      k.theta_dot = thetad_;
      k.G_disp = {X_, Y_};
      k.G_vel = {Xd_, Yd_};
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
// Histories: one row per output time; nothing is allocated when none is requested.

void Simulation::setup_history() {
  History& h = res_.history;
  h.names.push_back("t");
  for (const HistoryRequest& r : opt_.histories) {
    switch (r.channel) {
      case Channel::Theta: h.names.push_back("theta"); break;
      case Channel::ThetaDot: h.names.push_back("theta_dot"); break;
      case Channel::X: h.names.push_back("x"); break;
      case Channel::XDot: h.names.push_back("x_dot"); break;
      case Channel::Y: h.names.push_back("y"); break;
      case Channel::YDot: h.names.push_back("y_dot"); break;
      case Channel::Mode: h.names.push_back("mode"); break;
      case Channel::NormalForce: h.names.push_back("normal_force"); break;
      case Channel::FrictionForce: h.names.push_back("friction_force"); break;
      case Channel::CgAcceleration: h.names.push_back("cg_acceleration"); break;
      case Channel::GroundAcceleration: h.names.push_back("ground_acceleration"); break;
      case Channel::PointAcceleration:
        h.names.push_back(opt_.points[static_cast<std::size_t>(r.point)].name + "_acceleration");
        break;
    }
  }
  const double span = t_final_ - t_;
  const auto rows = static_cast<std::size_t>(std::min(1e7, span / history_dt_ + 2));
  h.columns.assign(h.names.size(), {});
  for (auto& c : h.columns) c.reserve(rows);
}

void Simulation::write_row(double t, const Kinematics& k, const Forcing& f) {
  History& h = res_.history;
  const State s = current_state();
  h.columns[0].push_back(t);
  for (std::size_t i = 0; i < opt_.histories.size(); ++i) {
    const HistoryRequest& r = opt_.histories[i];
    double v = 0.0;
    switch (r.channel) {
      case Channel::Theta: v = s.theta; break;
      case Channel::ThetaDot: v = s.theta_dot; break;
      case Channel::X: v = s.x; break;
      case Channel::XDot: v = s.x_dot; break;
      case Channel::Y: v = s.y; break;
      case Channel::YDot: v = s.y_dot; break;
      case Channel::Mode: v = static_cast<double>(mode_); break;
      case Channel::NormalForce: v = k.normal_force; break;
      case Channel::FrictionForce: v = k.friction_force; break;
      case Channel::CgAcceleration: v = k.G_acc.x + f.a_h; break;
      case Channel::GroundAcceleration:
        // At the record's last sample the forcing already belongs to the zero motion after
        // it; the row shows the sample itself, so that integrating the history gives the
        // record's final velocity.
        v = t == t_record_end_ ? motion_.accel_h_mps2.back() : f.a_h;
        break;
      case Channel::PointAcceleration: {
        const BodyPoint& p = opt_.points[static_cast<std::size_t>(r.point)];
        const Vec2 rp{p.x_m, p.y_m - model_.h};
        v = k.G_acc.x + k.theta_ddot * rotate_derivative(k.theta, rp).x -
            k.theta_dot * k.theta_dot * rotate(k.theta, rp).x + f.a_h;
        break;
      }
    }
    h.columns[i + 1].push_back(v);
  }
}

// Writes the rows whose output times fall in [current, t_end) (or up to t_end inclusive);
// state_at(t) must set the simulation state to time t (it is restored by the caller).
void Simulation::emit_outputs_until(double t_end, bool inclusive, const auto& state_at) {
  if (opt_.histories.empty()) return;
  const double t0 = motion_.start_time();
  while (next_output_ < t_end || (inclusive && next_output_ <= t_end)) {
    const Forcing f = state_at(next_output_);
    write_row(next_output_, kinematics(f), f);
    ++output_index_;
    next_output_ = t0 + static_cast<double>(output_index_) * history_dt_;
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
  if (opt_.record_events) res_.events.push_back({t_, kind, before, mode_, pivot_before, pivot_, current_state()});
  if (events_ >= opt_.max_events && !done_) {
    res_.termination = Termination::EventCapReached;
    res_.message = "stopped after max_events = " + std::to_string(opt_.max_events) + " events at t = " +
                   shortest(t_) + " s; the result covers the motion up to then";
    done_ = true;
  }
  if (stalled_events_ > 1000 && !done_) fail("no progress: more than 1000 mode changes at one instant");
}

// Linearised rocking's potential is K2's, the other modes' the true one: where the body switches
// between them tilted, the difference is booked as work so that the report closes.
void Simulation::switch_potential() {
  const double gap = model_.m * model_.g * (-rotate(theta_, model_.corner_vector(pivot_)).y - model_.h) -
                     linear_potential(pivot_, theta_);
  potential_is_linear_ = !potential_is_linear_;
  res_.energy.input_j += potential_is_linear_ ? -gap : gap;
}

void Simulation::set_mode(Mode m, Corner pivot, int sigma, EventKind kind) {
  const Mode before = mode_;
  const Corner pivot_before = pivot_;
  mode_ = m;
  pivot_ = pivot;
  sigma_ = sigma;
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
  pivot_held_ = false;
  if (potential_is_linear_ != (model_.linearized && m == Mode::Rock)) switch_potential();
  if (!quiet_) record_event(kind, before, pivot_before);
}

// Flat contact (theta = 0, theta' = 0) with the given slip velocity: rest, slide, or the
// start of rotation. `flags` force constraints that are exactly at their threshold now and
// violated just after (found by the rest fast path); docs/physics.md "Leaving rest".
void Simulation::choose_flat(const Forcing& f, double slip_velocity, Flags flags) {
  theta_ = 0.0;
  thetad_ = 0.0;
  xd_ = slip_velocity;
  if (!(f.g_eff(model_) > 0.0)) return fly_from_flat(slip_velocity);
  if (slip_velocity != 0.0) {
    const int sigma = sign_of(slip_velocity);
    const FlatForces ff = slide_forces(model_, f, sigma);
    if (ff.normal_left >= 0.0 && ff.normal_right >= 0.0) {
      if (mode_ != Mode::Slide || sigma != sigma_) set_mode(Mode::Slide, pivot_, sigma, EventKind::Slip);
      return;
    }
    // Kinetic friction tips it (mu_k > b/h). Unless the tilt it would reach before the slip
    // stops is below atol, which no step can resolve: then it slides flat (the end of the
    // slide / slide-rock / rock / impact cascades that follow a flat landing at speed).
    const Corner c = ff.normal_left < 0.0 ? Corner::Right : Corner::Left;
    PivotDynamics d;
    if (slide_rock_dynamics(model_, c, sigma, 0.0, 0.0, f, d) && sigma * d.pivot_acc_x < 0.0) {
      const double t_stop = slip_velocity / d.pivot_acc_x;
      if (0.5 * std::abs(d.theta_ddot) * t_stop * t_stop < atol_) {
        if (mode_ != Mode::Slide || sigma != sigma_) set_mode(Mode::Slide, pivot_, sigma, EventKind::Slip);
        return;
      }
    }
    choose_pivot(c, 0.0, 0.0, slip_velocity, f);
    return;
  }
  const FlatForces ff = rest_forces(model_, f);
  const double N = ff.normal_left + ff.normal_right;
  flags.uplift_right |= ff.normal_left < 0.0;
  flags.uplift_left |= ff.normal_right < 0.0;
  if (flags.slip == 0 && std::abs(ff.friction) > model_.mu_s * N) flags.slip = ff.friction > 0.0 ? -1 : 1;
  if (flags.uplift_right || flags.uplift_left) {
    // Rotation is demanded. It starts with the pivot sticking if friction allows, else with it
    // slipping, provided the slipping solution still turns the body that way; otherwise the
    // friction cannot hold the moment and the body slides flat (Shenton's slide region).
    const Corner c = flags.uplift_right ? Corner::Right : Corner::Left;
    // At the double threshold (mu_s = b/h: slip due at the same instant, flags.slip) the pivot
    // would stick only at equality, and just after it could not: the sticking start is taken
    // only with the friction strictly inside the cone there.
    const PivotDynamics d = rock_dynamics(model_, c, 0.0, 0.0, f);
    const double cone = model_.mu_s * d.contact_force.y * (flags.slip != 0 ? 1.0 - 1e-12 : 1.0);
    if (d.contact_force.y >= 0.0 && std::abs(d.contact_force.x) <= cone) {
      set_mode(Mode::Rock, c, 0, EventKind::Uplift);
      return;
    }
    const int sigma = d.contact_force.x > 0.0 ? -1 : 1;
    PivotDynamics ds;
    if (slide_rock_dynamics(model_, c, sigma, 0.0, 0.0, f, ds) && side(c) * ds.theta_ddot > 0.0) {
      if (ds.contact_force.y < 0.0) return lift_off(c);
      set_mode(Mode::SlideRock, c, sigma, EventKind::Uplift);
      return;
    }
    if (flags.slip == 0) flags.slip = ff.friction > 0.0 ? -1 : 1;
  }
  if (flags.slip != 0) {
    const int sigma = flags.slip;  // against the friction it needed
    const FlatForces fs = slide_forces(model_, f, sigma);
    if (fs.normal_left >= 0.0 && fs.normal_right >= 0.0) {
      xd_ = 0.0;
      set_mode(Mode::Slide, pivot_, sigma, mode_ == Mode::Slide ? EventKind::Reverse : EventKind::Slip);
      return;
    }
    // Kinetic friction alone tips it (mu_k > b/h): slide-rock from the start.
    const Corner c = fs.normal_left < 0.0 ? Corner::Right : Corner::Left;
    set_mode(Mode::SlideRock, c, sigma, EventKind::Slip);
    return;
  }
  if (mode_ != Mode::Rest) set_mode(Mode::Rest, pivot_, 0, EventKind::Stick);
}

// Contact at corner c only, with theta on c's side (or zero and turning towards it).
void Simulation::choose_pivot(Corner c, double theta, double theta_dot, double slip_velocity,
                              const Forcing& f, const PivotDynamics* sticking) {
  theta_ = theta;
  thetad_ = theta_dot;
  xd_ = slip_velocity;
  const Mode before = mode_;
  // Leaving the base is consistent only if the free corner would then move away from it
  // (P_c,y'' = -g_eff - theta'^2 (Rot r_c)_y >= 0 in flight). When it would not, a pivot
  // that cannot stick must slip: a slipping pivot with N >= 0 in either direction is taken.
  auto to_flight = [&] {
    const double free_corner_acc = -f.g_eff(model_) - theta_dot * theta_dot * rotate(theta, model_.corner_vector(c)).y;
    if (free_corner_acc < 0.0 && slip_velocity == 0.0) {
      for (int sigma : {1, -1}) {
        PivotDynamics d;
        if (slide_rock_dynamics(model_, c, sigma, theta, theta_dot, f, d) && d.contact_force.y >= 0.0 &&
            sigma * d.pivot_acc_x > -1e-9 * model_.g) {
          return set_mode(Mode::SlideRock, c, sigma, EventKind::PivotSlip);
        }
      }
    }
    lift_off(c);
  };
  if (!(f.g_eff(model_) > 0.0)) return lift_off(c);
  if (slip_velocity != 0.0) {
    const int sigma = sign_of(slip_velocity);
    PivotDynamics d;
    // No slipping solution (Painleve: mu_k too large for this posture): the slip is stopped
    // impulsively, the limit of a tangential impact, and the pivot starts from rest.
    if (!slide_rock_dynamics(model_, c, sigma, theta, theta_dot, f, d)) return tangential_impact(c, f);
    if (d.contact_force.y < 0.0) return to_flight();
    set_mode(Mode::SlideRock, c, sigma, before == Mode::Rest || before == Mode::Slide ? EventKind::Uplift
                                                                                       : EventKind::PivotSlip);
    return;
  }
  const PivotDynamics d = sticking ? *sticking : rock_dynamics(model_, c, theta, theta_dot, f);
  if (d.contact_force.y < 0.0) return to_flight();
  const EventKind kind = before == Mode::Rest || before == Mode::Slide ? EventKind::Uplift : EventKind::PivotStick;
  if (std::abs(d.contact_force.x) <= model_.mu_s * d.contact_force.y) {
    set_mode(Mode::Rock, c, 0, kind);
    return;
  }
  // The pivot slips, in the direction in which the slipping solution accelerates it.
  const int sigma = consistent_slip_direction(c, d.contact_force.x, f);
  if (sigma == 0) return hold_pivot(c, kind);
  PivotDynamics ds;
  slide_rock_dynamics(model_, c, sigma, theta, theta_dot, f, ds);
  if (ds.contact_force.y < 0.0) return to_flight();
  set_mode(Mode::SlideRock, c, sigma, before == Mode::Rock ? EventKind::PivotSlip : kind);
}

// The pivot corner c slips (xd_) where no slipping solution exists: an impulse at c stops it
// (P = -K^-1 v, v = (x', 0)), dissipating -v.K^-1 v / 2; lift-off if that impulse would pull.
void Simulation::tangential_impact(Corner c, const Forcing& f) {
  const Angle a = Angle::of(theta_);
  const Vec2 t = rotate_derivative(a, model_.corner_vector(c));
  const Vec2 G_vel = Vec2{xd_, 0.0} - thetad_ * t;
  const double E_before = mechanical_energy(model_, {}, G_vel, thetad_);
  const ImpactMatrix K = impact_matrix(model_, t, t);
  const double det = K.xx * K.yy - K.xy * K.yx;
  const Vec2 P{-K.yy * xd_ / det, K.yx * xd_ / det};
  if (!(P.y >= 0.0)) return lift_off(c);
  const Vec2 G_after = G_vel + model_.inverse_mass * P;
  const double w = thetad_ + dot(t, P) / model_.inertia_cg;
  // Flat, with a lobe below atol to come (as at an impact, rocking_impact): it rests.
  const double restoring = -side(c) * rock_dynamics(model_, c, a, w, f).theta_ddot;
  if (theta_ == 0.0 && restoring > 0.0 && w * w < 2.0 * restoring * atol_) {
    book_impact(E_before, 0.0);
    return choose_flat(f, 0.0, {});
  }
  book_impact(E_before, mechanical_energy(model_, {}, G_after, w));
  choose_pivot(c, theta_, w, 0.0, f);
}

// Painleve's case: the pivot can neither stick (friction limit exceeded) nor slip consistently
// in either direction. The pivot is held — the limit of a tangential impact — and the friction
// check is suspended until the demand is back within mu_s N (docs/physics.md).
void Simulation::hold_pivot(Corner c, EventKind kind) {
  set_mode(Mode::Rock, c, 0, kind);
  pivot_held_ = true;
}

// Slip direction at a pivot that cannot stick: against the friction it needed if the slipping
// solution then accelerates the pivot that way, else the other way; 0 when neither is consistent.
// At the stick limit with mu_k = mu_s the slipping solution starts with zero pivot acceleration
// (it equals the sticking one), so "that way" allows a round-off margin of 1e-9 g.
int Simulation::consistent_slip_direction(Corner c, double needed_friction, const Forcing& f) const {
  const int preferred = needed_friction > 0.0 ? -1 : 1;
  const double margin = 1e-9 * model_.g;
  for (int sigma : {preferred, -preferred}) {
    PivotDynamics d;
    if (slide_rock_dynamics(model_, c, sigma, theta_, thetad_, f, d) && sigma * d.pivot_acc_x > -margin)
      return sigma;
  }
  return 0;
}

// Both corners leave the base at once (apparent gravity <= 0), keeping the slip velocity.
void Simulation::fly_from_flat(double slip_velocity) {
  theta_ = 0.0;
  thetad_ = 0.0;
  X_ = x_;
  Y_ = 0.0;
  Xd_ = slip_velocity;
  Yd_ = 0.0;
  set_mode(Mode::Flight, pivot_, 0, EventKind::Liftoff);
}

// The pivot corner leaves the base: flight from the current pivot state (theta_, thetad_, x_, xd_).
void Simulation::lift_off(Corner c) {
  const Vec2 r = model_.corner_vector(c);
  const Vec2 G = Vec2{x_ + r.x, 0.0} - rotate(theta_, r);
  const Vec2 Gv = Vec2{xd_, 0.0} - thetad_ * rotate_derivative(theta_, r);
  X_ = G.x;
  Y_ = G.y - model_.h;
  Xd_ = Gv.x;
  Yd_ = Gv.y;
  set_mode(Mode::Flight, c, 0, EventKind::Liftoff);
}

void Simulation::start() {
  const InitialState& in = opt_.initial;
  x_ = in.x;
  const Segment s = segment();
  const Forcing f = s.at(t_);
  mode_ = Mode::Rest;
  if (in.theta != 0.0 || in.theta_dot != 0.0) {
    const double dir = in.theta != 0.0 ? in.theta : in.theta_dot;
    left_rest_ = true;
    mode_ = Mode::Rock;  // the initial mode is reported as first_mode
    choose_pivot(dir > 0 ? Corner::Right : Corner::Left, in.theta, in.theta_dot, in.x_dot, f);
    res_.first_mode = mode_;
  } else {
    choose_flat(f, in.x_dot, {});
    if (mode_ != Mode::Rest) left_rest_ = true;
  }
  // The initial energy is of the mode chosen (K2's potential if it rocks linearised): nothing
  // to book for the switch into it.
  potential_is_linear_ = model_.linearized && mode_ == Mode::Rock;
  res_.energy.input_j = 0.0;
  const Kinematics k = kinematics(f);
  res_.energy.initial_j = reported_energy(k);
  observe(k, f);
}

// ------------------------------------------------------------------------------------------
// Rest: every constraint is linear in t on a sample interval, so checking the interval ends
// is exact and the crossing time is a linear root. No integration (the rest fast path).

// Whether the body can rest under base acceleration (a_h, g_eff): both normal forces and the
// friction demand within the static bound (docs/physics.md eq. R1-R3), per unit mass.
bool rest_holds(const Model& model, double a_h, double g_eff) {
  return model.h * a_h + model.b[1] * g_eff >= 0.0 && model.b[0] * g_eff - model.h * a_h >= 0.0 &&
         model.mu_s * g_eff >= std::abs(a_h);
}

// The smallest rest margin over the samples [j, j + n) against bounds shrunk by 1e-12
// relative, -k_lo g_eff < a_h < k_hi g_eff with k = min(mu_s, b/h), and g_eff > 0; a margin
// > 0 means every one of them certainly rests. Branch-free, so that it vectorises. Also the
// peak |a_h| over them.
template <bool kVertical>
double rest_margin(const Model& model, const double* ah, const double* av, std::size_t j, std::size_t n,
                   double& peak) {
  constexpr double kShrink = 1.0 - 1e-12;
  const double k_hi = kShrink * std::min(model.mu_s, model.b[0] / model.h);
  const double k_lo = kShrink * std::min(model.mu_s, model.b[1] / model.h);
  double margin = kInf, p = peak;
#pragma omp simd reduction(min : margin) reduction(max : p)
  for (std::size_t i = j; i < j + n; ++i) {
    const double g_eff = kVertical ? model.g + av[i] : model.g;
    margin = std::min(margin, std::min(kVertical ? g_eff : kInf, std::min(k_hi * g_eff - ah[i], ah[i] + k_lo * g_eff)));
    p = std::max(p, std::abs(ah[i]));
  }
  peak = p;
  return margin;
}

// The rest fast path: from a sample where it rests, run over the following samples while the
// body keeps resting at each of them (then it rests in between: the constraints are linear in
// t). Costs one pass over the samples; nothing is integrated. Blocks that certainly rest
// (rest_margin) are passed whole; the first block that may not is scanned with the exact test.
void Simulation::skip_resting_samples() {
  const auto& ts = motion_.time_s;
  const double* ah = motion_.accel_h_mps2.data();
  const double* av = motion_.has_vertical() ? motion_.accel_v_mps2.data() : nullptr;
  const std::size_t n = ts.size();
  constexpr std::size_t kBlock = 32;
  std::size_t j = k_;
  double peak = 0.0;
  for (; j + kBlock <= n; j += kBlock) {
    double block_peak = peak;
    const double margin = av ? rest_margin<true>(model_, ah, av, j, kBlock, block_peak)
                             : rest_margin<false>(model_, ah, av, j, kBlock, block_peak);
    if (!(margin > 0.0)) break;
    peak = block_peak;
  }
  for (; j < n; ++j) {
    const double g_eff = model_.g + (av ? av[j] : 0.0);
    if (!rest_holds(model_, ah[j], g_eff)) break;
    peak = std::max(peak, std::abs(ah[j]));
  }
  if (j <= k_ + 1) return;  // not even the current interval: the per-interval path decides
  const std::size_t last = j - 1;  // it rests at samples k_ .. last
  res_.time_in_mode.rest += ts[last] - t_;
  res_.peak_abs_acceleration_mps2 = std::max(res_.peak_abs_acceleration_mps2, peak);
  for (double& p : res_.peak_point_acceleration_mps2) p = std::max(p, peak);
  t_ = ts[last];
  k_ = std::min(last, n - 2);
}

void Simulation::advance_rest(const Segment& s) {
  if (opt_.histories.empty() && t_ == s.t0 && t_ < t_record_end_) {
    const double t_before = t_;
    skip_resting_samples();
    if (t_ != t_before) return;
  }
  const double width = model_.b[0] + model_.b[1];
  // Constraint values per unit mass: N_L, N_R, mu_s N - F, mu_s N + F.
  auto constraints = [&](const Forcing& f, std::array<double, 4>& c) {
    const double g_eff = f.g_eff(model_);
    c[0] = (model_.h * f.a_h + model_.b[1] * g_eff) / width;
    c[1] = (model_.b[0] * g_eff - model_.h * f.a_h) / width;
    c[2] = model_.mu_s * g_eff - f.a_h;
    c[3] = model_.mu_s * g_eff + f.a_h;
  };
  const Forcing f0 = s.at(t_);
  const Forcing f1 = s.at(s.t1);
  std::array<double, 4> c0{}, c1{};
  constraints(f0, c0);
  constraints(f1, c1);
  // A constraint within round-off of zero at the start counts as zero: it is violated now only
  // if it is decreasing (otherwise rest -> slip -> stick would repeat at one instant).
  const double round_off = 1e-12 * (model_.g + std::abs(f0.a_h) + std::abs(f0.a_v));
  double t_cross = kInf;
  std::array<bool, 4> hit{};
  for (int i = 0; i < 4; ++i) {
    double tc = kInf;
    if (c0[i] < -round_off) {
      tc = t_;
    } else if (c1[i] < 0.0) {
      tc = t_ + (s.t1 - t_) * std::max(0.0, c0[i]) / (std::max(0.0, c0[i]) - c1[i]);
    }
    if (tc < t_cross - 1e-15) {
      t_cross = tc;
      hit = {};
    }
    if (tc != kInf && std::abs(tc - t_cross) <= 1e-15) hit[static_cast<std::size_t>(i)] = true;
  }
  const double t_stop = std::min(t_cross, s.t1);
  emit_outputs_until(t_stop, false, [&](double t) { return s.at(t); });
  res_.time_in_mode.rest += t_stop - t_;
  res_.peak_abs_acceleration_mps2 =
      std::max({res_.peak_abs_acceleration_mps2, std::abs(f0.a_h), std::abs(s.at(t_stop).a_h)});
  for (double& p : res_.peak_point_acceleration_mps2) p = std::max({p, std::abs(f0.a_h), std::abs(s.at(t_stop).a_h)});
  t_ = t_stop;
  if (t_cross == kInf || t_cross > s.t1) return;
  // At the crossing the violated constraint is exactly zero: pass which one it was.
  choose_flat(s.at(t_), 0.0, {hit[0], hit[1], hit[2] ? -1 : (hit[3] ? 1 : 0)});
}

// ------------------------------------------------------------------------------------------
// Slide: x'' = c0 + c1 tau on the interval, so x' is quadratic and x cubic in tau = t - t_.
// The stick time is the first root of sigma x'(tau) (closed form, the slide fast path).

namespace {
// First tau in (0, tau_max] where q(tau) = A tau^2 + B tau + C (C >= 0) reaches zero from above.
double first_root(double A, double B, double C, double tau_max) {
  if (C <= 0.0) {
    if (B < 0.0 || (B == 0.0 && A < 0.0)) return 0.0;
    if (A < 0.0) {
      const double r = -B / A;
      return r <= tau_max ? r : kInf;
    }
    return kInf;
  }
  if (A == 0.0) {
    if (B >= 0.0) return kInf;
    const double r = -C / B;
    return r <= tau_max ? r : kInf;
  }
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return kInf;
  const double sq = std::sqrt(disc);
  const double q = -0.5 * (B + (B >= 0 ? sq : -sq));  // stable pair of roots q/A and C/q
  double best = kInf;
  for (double r : {q / A, q != 0.0 ? C / q : kInf})
    if (r > 0.0 && r <= tau_max) best = std::min(best, r);
  return best;
}
}  // namespace

void Simulation::advance_slide(const Segment& s) {
  const Forcing f0 = s.at(t_);
  const double mu = model_.mu_k;
  const double sg = static_cast<double>(sigma_);
  const double c0 = slide_acceleration(model_, f0, sigma_);
  const double c1 = -(s.sh + sg * mu * s.sv);
  const double tau_max = s.t1 - t_;
  const double v0 = xd_, x0 = x_;
  // sigma x'(tau) = sigma v0 + sigma c0 tau + sigma c1 tau^2 / 2. Starting from zero slip
  // velocity at the friction limit (mu_k = mu_s), sigma c0 is zero up to round-off and the
  // trend c1 decides.
  double b = sg * c0;
  if (v0 == 0.0 && std::abs(b) <= 1e-12 * (model_.g + std::abs(f0.a_h) + std::abs(f0.a_v))) b = 0.0;
  double tau_stick = first_root(0.5 * sg * c1, b, std::max(0.0, sg * v0), tau_max);
  // Apparent gravity reaching zero: liftoff into flight.
  const double g0 = f0.g_eff(model_);
  if (!(g0 > 0.0)) return fly_from_flat(xd_);
  double tau_fly = kInf;
  if (s.sv < 0.0) tau_fly = g0 / -s.sv;
  if (tau_fly > tau_max) tau_fly = kInf;
  const double tau = std::min({tau_stick, tau_fly, tau_max});
  auto x_at = [&](double u) { return x0 + u * (v0 + u * (0.5 * c0 + u * c1 / 6.0)); };
  auto v_at = [&](double u) { return v0 + u * (c0 + 0.5 * c1 * u); };
  emit_outputs_until(t_ + tau, false, [&](double t) {
    x_ = x_at(t - t_ + 0.0);
    xd_ = v_at(t - t_);
    return s.at(t);
  });
  x_ = x0;
  xd_ = v0;
  // Friction dissipation mu_k m ∫ g_eff |x'| dt: v keeps its sign on the piece, so without
  // vertical motion it is mu_k m g |dx|; with it the integrand is cubic and 2-point
  // Gauss-Legendre is exact. The input work then closes the balance: W = dKE + D.
  const double x1 = x_at(tau);
  const double v1 = v_at(tau);
  double friction = mu * model_.m * model_.g * std::abs(x1 - x0);
  if (motion_.has_vertical()) {
    const double gx = 0.5 / std::sqrt(3.0);
    friction = 0.0;
    for (double node : {0.5 - gx, 0.5 + gx}) {
      const double u = node * tau;
      friction += 0.5 * tau * mu * model_.m * s.at(t_ + u).g_eff(model_) * std::abs(v_at(u));
    }
  }
  res_.energy.friction_j += friction;
  res_.energy.input_j += 0.5 * model_.m * (v1 * v1 - v0 * v0) + friction;
  res_.slide_path += std::abs(x1 - x0);
  res_.time_in_mode.slide += tau;
  t_ += tau;
  x_ = x1;
  xd_ = tau == tau_stick ? 0.0 : v1;
  const Forcing f1 = s.at(t_);
  // Translation only: every point of the body has the absolute acceleration -sigma mu_k g_eff.
  observe_slide(x_);
  const double peak = model_.mu_k * std::max(f0.g_eff(model_), f1.g_eff(model_));
  res_.peak_abs_acceleration_mps2 = std::max(res_.peak_abs_acceleration_mps2, peak);
  for (double& p : res_.peak_point_acceleration_mps2) p = std::max(p, peak);
  if (tau == tau_fly) {
    fly_from_flat(xd_);  // g_eff = 0 (not re-tested: round-off could keep it sliding forever)
  } else if (tau == tau_stick) {
    choose_flat(f1, 0.0, {});
  }
}

// ------------------------------------------------------------------------------------------
// Integrated modes. Layouts (c, s = cos, sin theta carried as states, see Angle):
//   rock       [theta, theta', c, s, W]
//   slide-rock [theta, theta', x, x', c, s, W, D, path]
//   flight     [X, Y, theta, X', Y', theta', W, D, path]
// W, D, path are quadratures (work input, friction dissipation, slid path), not error-controlled;
// a pivot that sticks neither dissipates by friction nor slides, so rock carries W only.

int Simulation::state_size() const { return mode_ == Mode::Rock ? kRockStates : kStates; }
int Simulation::controlled_size() const { return mode_ == Mode::Rock ? kRockControlled : kControlled; }

void Simulation::pack(StateVec& y) const {
  y.fill(0.0);
  const Angle a = Angle::of(theta_);
  const double c = a.c, sn = a.s;
  switch (mode_) {
    case Mode::Rock: y[0] = theta_; y[1] = thetad_; y[2] = c; y[3] = sn; break;
    case Mode::SlideRock: y[0] = theta_; y[1] = thetad_; y[2] = x_; y[3] = xd_; y[4] = c; y[5] = sn; break;
    case Mode::Flight: y[0] = X_; y[1] = Y_; y[2] = theta_; y[3] = Xd_; y[4] = Yd_; y[5] = thetad_; break;
    default: break;
  }
}

void Simulation::unpack(const StateVec& y) {
  switch (mode_) {
    case Mode::Rock: theta_ = y[0]; thetad_ = y[1]; break;
    case Mode::SlideRock: theta_ = y[0]; thetad_ = y[1]; x_ = y[2]; xd_ = y[3]; break;
    case Mode::Flight: X_ = y[0]; Y_ = y[1]; theta_ = y[2]; Xd_ = y[3]; Yd_ = y[4]; thetad_ = y[5]; break;
    default: break;
  }
}

bool Simulation::derivatives(const Segment& s, double t, const StateVec& y, StateVec& dy) const {
  const Forcing f = s.at(t);
  const double m = model_.m;
  switch (mode_) {
    case Mode::Rock:
      return model_.linearized ? linear_rock_derivatives(s, t, y, dy) : RockRhs(model_, pivot_, s)(t, y, dy);
    case Mode::SlideRock: {
      const Angle a{y[0], y[4], y[5]};
      PivotDynamics d;
      if (!slide_rock_dynamics(model_, pivot_, sigma_, a, y[1], f, d)) return false;
      const Vec2 Gv = Vec2{y[3], 0.0} - y[1] * rotate_derivative(a, model_.corner_vector(pivot_));
      dy[0] = y[1];
      dy[1] = d.theta_ddot;
      dy[2] = y[3];
      dy[3] = d.pivot_acc_x;
      dy[4] = -y[5] * y[1];
      dy[5] = y[4] * y[1];
      dy[6] = -m * (f.a_h * Gv.x + f.a_v * Gv.y);
      // sigma x' rather than |x'|: equal while the mode holds, and smooth through the stick
      // event, so the dense output is exact where a step is cut there.
      dy[7] = model_.mu_k * std::max(0.0, d.contact_force.y) * sigma_ * y[3];
      dy[8] = sigma_ * y[3];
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
  if (mode_ == Mode::Rock) return rock_probe(s, t, y, p);
  auto& g = p.guard;
  g.fill(kInf);
  const Forcing f = s.at(t);
  const double limit = overturn_guard_angle_;
  // p.kin's other fields are never written (a probe is all observe() needs) and stay zero.
  switch (mode_) {
    case Mode::SlideRock: {
      set_angle_guards(y, g);
      PivotDynamics d;
      slide_rock_dynamics(model_, pivot_, sigma_, Angle{y[0], y[4], y[5]}, y[1], f, d);
      g[static_cast<int>(Guard::PivotStick)] = sigma_ * y[3];
      g[static_cast<int>(Guard::Lift)] = d.contact_force.y;
      p.kin.theta_ddot = d.theta_ddot;
      p.kin.G_acc = model_.inverse_mass * d.contact_force - Vec2{f.a_h, f.g_eff(model_)};
      break;
    }
    case Mode::Flight: {
      const Vec2 G{y[0], model_.h + y[1]};
      const Angle a = Angle::of(y[2]);
      g[static_cast<int>(Guard::LandLeft)] = (G + rotate(a, model_.corner_vector(Corner::Left))).y;
      g[static_cast<int>(Guard::LandRight)] = (G + rotate(a, model_.corner_vector(Corner::Right))).y;
      g[static_cast<int>(Guard::Overturn)] = limit - std::abs(y[2]);
      p.kin.theta_ddot = 0.0;
      p.kin.G_acc = -1.0 * Vec2{f.a_h, f.g_eff(model_)};
      break;
    }
    default:
      p.kin.theta_ddot = 0.0;
      p.kin.G_acc = {};
      break;
  }
  const bool flight = mode_ == Mode::Flight;
  p.kin.theta = flight ? y[2] : y[0];
  p.kin.theta_dot = flight ? y[5] : y[1];
}

// Round-off level of each guard: lengths and angles at atol, forces at 1e-9 m g.
double Simulation::guard_floor(Guard g) const {
  switch (g) {
    case Guard::Lift:
    case Guard::PivotSlip: return 1e-9 * model_.m * model_.g;
    default: return atol_;
  }
}

void Simulation::advance_integrated(const Segment& s) {
  StepperStats stats;
  integrate(s, stats);
  res_.tolerances.steps += stats.accepted;
  res_.tolerances.rejected_steps += stats.rejected;
  res_.tolerances.rhs_evaluations += stats.rhs;
}

void Simulation::integrate(Segment s, StepperStats& stats) {
  const int n = state_size();
  const int nc = controlled_size();
  auto rhs = [&](double t, const StateVec& yy, StateVec& d) { return derivatives(s, t, yy, d); };
  RockRhs rock(model_, pivot_, s);  // reset with s and the pivot
  // K2's kinematics are those at theta = 0, and so is its work input (also in linear_rock_derivatives).
  double t_x = 0.0;  // set with the pivot
  auto linear_rock_rhs = [&](double t, const StateVec& yy, StateVec& d) {
    return linear_rock_derivatives(s, t, yy, d);
  };
  StateVec& y = carry_.y;
  StateVec& dy = carry_.dy;
  // The guards at the step start and end; swapped, not copied, when a step is taken.
  Probe* p0 = &carry_.p0;
  // The mode's start at t_: the pivot's RHS, state, derivative, guards and (Hairer's estimate)
  // the first step. Also run in place after an impact that keeps the body rocking, the common
  // event.
  auto enter_mode = [&] {
    rock = RockRhs(model_, pivot_, s);
    t_x = -model_.radius[index(pivot_)];  // K2's lever of a_h (its work rate: linear_rock_derivatives)
    pack(y);
    const bool rock_rhs = mode_ == Mode::Rock && !model_.linearized;
    if (!(rock_rhs ? rock(t_, y, dy) : rhs(t_, y, dy))) return fail("the equations of motion have no finite solution");
    ++stats.rhs;
    if (mode_ == Mode::Rock) {
      rock_probe(s, t_, y, *p0);
    } else {
      probe(s, t_, y, *p0);
    }
    if (h_next_ > 0.0) return;  // the controller's proposal
    // Over the motion variables only (cos and sin are O(1) and would hide a small theta').
    const int n_motion = mode_ == Mode::Rock ? 2 : (mode_ == Mode::SlideRock ? 4 : 6);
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
    // past the return, so one step covers the lobe (the event scan below brackets the return:
    // the lobe spans most of its 16 points); error control shortens it where needed.
    if (mode_ != Mode::Flight && y[0] == 0.0 && dy[1] * y[1] < 0.0)
      h_next_ = std::max(h_next_, kFirstLobeSteps * std::abs(y[1] / dy[1]));
  };
  enter_mode();
  if (done_) return;

  // A guard that starts at zero (e.g. theta = 0 just after an impact) is treated as positive:
  // the body is moving into the mode, and a return is found by scanning inside the step.
  DenseStep& step = carry_.step;
  Probe* p1 = &carry_.p1;
  Probe& pm = carry_.pm;
  // Linearised rocking without vertical motion is advanced in closed form: one exact step per
  // sample interval, at most 0.2 / p long so that no guard can cross and recross inside it.
  const bool closed_form = mode_ == Mode::Rock && model_.linearized && !motion_.has_vertical();
  LinearRocking exact;
  // cos, sin and the work (y[2..4]) are not needed by K2's event functions: they are set at
  // step ends and stops only.
  auto interpolate = [&](double t, StateVec& yy) {
    if (!closed_form) return step.eval(t, yy);
    exact.eval(t, yy[0], yy[1]);
  };
  while (!done_) {
    if (!(t_ < s.t1)) {
      // The next sample interval, with the same state, derivative and guards; at the record's
      // end the forcing may jump, and the caller starts afresh.
      if (s.t1 >= t_record_end_) break;
      s = segment();
      if (mode_ == Mode::Rock) rock = RockRhs(model_, pivot_, s);
    }
    const double t_start = t_;
    if (closed_form) {
      exact = LinearRocking(model_, pivot_, t_, s.at(t_).a_h, s.sh, y[0], y[1]);
      double h = std::min(s.t1 - t_, 0.2 / exact.p);
      // Just after an impact (theta = 0) the first step is at most 1.25 of the coming lobes,
      // as for Dormand-Prince below, so that the return is bracketed by the event scan.
      if (!(p0->guard[static_cast<int>(Guard::Impact)] > 0.0) && dy[1] * y[1] < 0.0)
        h = std::min(h, kFirstLobeSteps * std::abs(y[1] / dy[1]));
      t_ = h == s.t1 - t_ ? s.t1 : t_ + h;
      interpolate(t_, y);
      y[2] = std::cos(y[0]);
      y[3] = std::sin(y[0]);
      y[4] = exact.work_input(model_.m, t_x, t_);
      ++stats.accepted;
      ++stats.rhs;
      if (!rhs(t_, y, dy)) return fail("the equations of motion have no finite solution");
    } else {
      double h = h_next_;
      // One instantiation per right-hand side: no model test inside the stages.
      const double h_max = s.t1 - t_;
      const bool ok =
          mode_ != Mode::Rock ? dopri5_step<kStates, kControlled>(rhs, opt_.rtol, atol_, t_, y, dy, h, h_max, step, stats)
          : model_.linearized
              ? dopri5_step<kRockStates, kRockControlled, kRockChecked>(linear_rock_rhs, opt_.rtol, atol_, t_, y, dy, h, h_max, step, stats)
              : dopri5_step<kRockStates, kRockControlled, kRockChecked>(rock, opt_.rtol, atol_, t_, y, dy, h, h_max, step, stats);
      if (!ok) {
        unpack(y);  // a failed step leaves t_ and y unchanged
        return fail("step size underflow in mode " + std::string(to_string(mode_)));
      }
      if (s.t1 - t_ < 1e-14 * std::max(1.0, std::abs(t_))) t_ = s.t1;
      h_next_ = h;
    }
    if (mode_ == Mode::Rock) {
      rock_probe(s, t_, y, *p1);
    } else {
      probe(s, t_, y, *p1);
    }
    if (pivot_held_ && p1->guard[static_cast<int>(Guard::PivotSlip)] > 0.0) pivot_held_ = false;

    // Earliest guard crossing in (t_start, t_].
    auto guard_at = [&](int i, double t) {
      StateVec yy{};
      interpolate(t, yy);
      probe(s, t, yy, pm);
      return pm.guard[static_cast<std::size_t>(i)];
    };
    double t_event = kInf;
    int which = -1;
    // Most steps end with every guard positive, or theta' still turned back (a turn counts only
    // away -> back, below): one test of all of them first.
    constexpr int kTurn = static_cast<int>(Guard::Turn);
    static_assert(kTurn == kGuards - 1);
    double lowest = p0->guard[kTurn] > 0.0 ? p1->guard[kTurn] : kInf;
    for (int i = 0; i < kTurn; ++i) lowest = std::min(lowest, p1->guard[static_cast<std::size_t>(i)]);
    for (int i = 0; lowest <= 0.0 && i < kGuards; ++i) {
      const double g_end = p1->guard[static_cast<std::size_t>(i)];
      if (!(g_end <= 0.0)) continue;
      double ga = p0->guard[static_cast<std::size_t>(i)];
      if (i == static_cast<int>(Guard::Turn)) {
        if (!(ga > 0.0)) continue;  // only away -> back
        // A turning point is located only for the largest |theta|: most lobes (a Zeno
        // sequence's) cannot exceed the maximum so far, and locating them costs a root each.
        const double bound = closed_form || mode_ != Mode::Rock ? kInf : step.bound(0);
        if (bound <= res_.max_abs_theta && bound <= res_.max_theta_over_alpha * model_.alpha[index(pivot_)]) continue;
      }
      if (i == static_cast<int>(Guard::PivotSlip) && pivot_held_) continue;
      // A guard that starts at zero and stays within round-off of it (a grazing start, e.g. a
      // corner that has just lifted off with zero normal velocity and acceleration) is not an
      // event: only a clear move out of the mode is.
      // Just after an impact theta = 0 with theta' into the mode: that start is not grazing.
      const bool entering = i == static_cast<int>(Guard::Impact) && side(pivot_) * p0->kin.theta_dot > 0.0;
      if (!(ga > 0.0) && !entering && g_end > -guard_floor(static_cast<Guard>(i))) continue;
      // theta and theta' of rock and slide-rock are components of the dense output: quartics
      // in s = (t - t_start) / h, scanned and solved as such; the other guards need a probe.
      const int component = i == static_cast<int>(Guard::Impact) ? 0 : (i == static_cast<int>(Guard::Turn) ? 1 : -1);
      const bool polynomial = component >= 0 && !closed_form && mode_ != Mode::Flight;
      const std::array<double, 5> poly = polynomial ? step.component_polynomial(component, side(pivot_)) : std::array<double, 5>{};
      auto guard_on_grid = [&](int j) {
        return polynomial ? quartic(poly, j / 16.0) : guard_at(i, t_start + (t_ - t_start) * j / 16.0);
      };
      int j_start = 0;  // the step is bracketed from its 16th j_start on
      if (!(ga > 0.0)) {
        // Started at (or numerically just below) zero: the last of the first run of positive
        // points of 16 brackets the return.
        j_start = -1;
        for (int j = 1; j < 16; ++j) {
          const double gj = guard_on_grid(j);
          if (gj > 0.0) {
            j_start = j;
            ga = gj;
          } else if (j_start > 0) {
            break;
          }
        }
      }
      double b = t_;  // where the guard is first <= 0
      if (j_start < 0) {
        b = t_start;  // it never entered the mode: the event is immediate
      } else if (polynomial) {
        double sa = j_start / 16.0, sb = 1.0;
        bracket_crossing(poly, sa, sb, ga, g_end, event_tol_ / step.h);
        if (sb < 1.0) b = step.t0 + sb * step.h;
      } else {
        // Illinois false position on the dense output, to event_tol_s, and to no less than 8 ulp
        // of t (an event_tol below the spacing of doubles at t could not shrink the bracket).
        double a = t_start + (t_ - t_start) * j_start / 16.0, gb = g_end;
        const double tol = std::max(event_tol_, 8.0 * (std::nextafter(b, kInf) - b));
        int last = 0;
        for (int iteration = 0; b - a > tol && iteration < kMaxLocatorIterations; ++iteration) {
          const double tm = (a * gb - b * ga) / (gb - ga);
          const double tc = std::clamp(tm, a + 0.1 * tol, b - 0.1 * tol);
          const double gm = guard_at(i, tc);
          if (gm > 0.0) {
            a = tc;
            ga = gm;
            if (last == 1) gb *= 0.5;
            last = 1;
          } else {
            b = tc;
            gb = gm;
            if (last == -1) ga *= 0.5;
            last = -1;
          }
        }
      }
      if (b < t_event) {
        t_event = b;
        which = i;
      }
    }

    const double t_stop = std::min(t_event, t_);
    // y becomes the state at the stop (the dense output still holds the whole step).
    StateVec& y_stop = y;
    if (t_stop < t_) {
      interpolate(t_stop, y_stop);
      if (closed_form) y_stop[4] = exact.work_input(model_.m, t_x, t_stop);
      probe(s, t_stop, y_stop, *p1);
    }

    // Outputs and observation up to the stop.
    emit_outputs_until(t_stop, false, [&](double t) {
      StateVec yy{};
      interpolate(t, yy);
      unpack(yy);
      return s.at(t);
    });
    // Quadratures: work input, then (slide-rock, flight) friction and slid path.
    for (int i = nc; i < n; ++i) {
      double& total = i == nc ? res_.energy.input_j : (i == nc + 1 ? res_.energy.friction_j : res_.slide_path);
      total += y_stop[i];
      y_stop[i] = 0.0;
    }
    const double dt_mode = t_stop - t_start;
    if (mode_ == Mode::Rock) res_.time_in_mode.rock += dt_mode;
    if (mode_ == Mode::SlideRock) res_.time_in_mode.slide_rock += dt_mode;
    if (mode_ == Mode::Flight) res_.time_in_mode.flight += dt_mode;
    t_ = t_stop;
    unpack(y_stop);
    const Forcing f = s.at(t_);
    observe(p1->kin, f);

    if (which == static_cast<int>(Guard::Turn)) {
      // A turning point of theta (max |theta|), not a mode change: resume from there.
      rhs(t_, y, dy);
      std::swap(p0, p1);
      p0->guard[static_cast<int>(Guard::Turn)] = 0.0;
      continue;
    }
    if (which < 0) {
      std::swap(p0, p1);
      continue;
    }

    h_next_ = 0.0;  // a new mode starts with a fresh step estimate
    const Guard ev = static_cast<Guard>(which);
    switch (ev) {
      case Guard::Impact: {
        theta_ = 0.0;
        const Mode before = mode_;
        rocking_impact(thetad_, mode_ == Mode::SlideRock ? xd_ : 0.0, f);
        // Rock to rock at the same instant (not a Zeno end): the same state layout, so the
        // loop goes on with the new pivot rather than returning to run() and back.
        if (done_ || before != Mode::Rock || mode_ != Mode::Rock || t_ != t_stop) return;
        if (!(t_ < s.t1)) {
          if (s.t1 >= t_record_end_) return;
          s = segment();
        }
        enter_mode();
        continue;
      }
      case Guard::Overturn: {
        res_.overturned = true;
        if (std::isnan(res_.overturn_time_s)) res_.overturn_time_s = t_;
        record_event(EventKind::Overturn, mode_, pivot_);
        overturn_guard_angle_ = kInf;
        if (opt_.stop_on_overturn || opt_.overturn_angle_rad >= std::numbers::pi / 2 - 1e-12) {
          res_.termination = Termination::Overturned;
          res_.message = "overturned: |theta| reached " + shortest(opt_.overturn_angle_rad) + " rad";
          done_ = true;
        }
        return;
      }
      case Guard::Lift: {
        lift_off(pivot_);
        return;
      }
      case Guard::PivotSlip: {
        const PivotDynamics d = rock_dynamics(model_, pivot_, theta_, thetad_, f);
        xd_ = 0.0;
        const int sigma = consistent_slip_direction(pivot_, d.contact_force.x, f);
        if (sigma == 0) return hold_pivot(pivot_, EventKind::PivotStick);
        // Still flat (the slip is due at the instant of uplift): if slipping would turn the body
        // back into the base rather than lift it, it slides flat.
        PivotDynamics ds;
        if (theta_ == 0.0 && thetad_ == 0.0 && slide_rock_dynamics(model_, pivot_, sigma, 0.0, 0.0, f, ds) &&
            !(side(pivot_) * ds.theta_ddot > 0.0))
          return choose_flat(f, 0.0, {false, false, sigma});
        set_mode(Mode::SlideRock, pivot_, sigma, EventKind::PivotSlip);
        return;
      }
      case Guard::PivotStick: {
        choose_pivot(pivot_, theta_, thetad_, 0.0, f);
        return;
      }
      case Guard::LandLeft:
      case Guard::LandRight: {
        landing(ev == Guard::LandLeft ? Corner::Left : Corner::Right, f);
        return;
      }
      default: return;
    }
  }
}

// Impact of the rotating body on its other corner at theta = 0 (seed eq. 2.1-2.3): from a
// sticking pivot the angular velocity scales by e while the impulse stays in the friction cone,
// else the new pivot slips (impact_maps.hpp); from a slipping one the new corner's impact is
// plastic with friction. A sequence that would end within zeno_tail_s is summed analytically and
// ends at its accumulation point.
void Simulation::rocking_impact(double theta_dot_before, double slip_velocity, const Forcing& f) {
  const Corner old_pivot = pivot_;
  const Corner c = other(old_pivot);
  // theta = 0 before and after: the CG is at the same height, so the impact takes kinetic energy
  // only; about a sticking pivot that is I_O theta'^2 / 2.
  double E_before = 0.5 * model_.inertia_corner[index(old_pivot)] * theta_dot_before * theta_dot_before;
  ++res_.impacts;
  double omega = 0.0;
  if (slip_velocity == 0.0) {
    const RockingImpact jump = detail::rocking_impact(model_, old_pivot, theta_dot_before);
    omega = jump.theta_dot;
    slip_velocity = std::abs(jump.slip_velocity) < 1e-12 ? 0.0 : jump.slip_velocity;
  } else {
    // The pivot was slipping: the impact at the new corner is the plastic, friction-limited
    // one of a landing (the e rule, derived for a sticking pivot, could add energy here).
    Vec2 Gv = kinematics(f, false).G_vel;
    E_before = mechanical_energy(model_, {}, Gv, theta_dot_before);
    double w = theta_dot_before;
    corner_impact(c, 0.0, Gv, w);
    omega = w;
    slip_velocity = (Gv + w * rotate_derivative(0.0, model_.corner_vector(c))).x;
    // Turning back towards the old corner would drive that corner into the base: it is stopped
    // as well, and the body lands flat, moving with its CG.
    if (side(c) * omega < 0.0) {
      omega = 0.0;
      slip_velocity = Gv.x;
    }
    if (std::abs(slip_velocity) < 1e-12) slip_velocity = 0.0;
  }
  pivot_ = c;
  // CG velocity after the impact about the new pivot.
  auto energy_after = [&](double w) {
    if (slip_velocity == 0.0) return 0.5 * model_.inertia_corner[index(c)] * w * w;
    const Vec2 Gv = Vec2{slip_velocity, 0.0} - w * rotate_derivative(0.0, model_.corner_vector(c));
    return mechanical_energy(model_, {}, Gv, w);
  };
  // Zeno: the half-cycle of the next rocking lobe is T0 = 2 |omega / theta''(0)| while gravity
  // pulls back; the lobes shrink by e each impact, so the rest of the sequence lasts T0 / (1 - e).
  // Below a tail of 20 event_tol / (1 - e)^2 the impact sequence is no longer resolvable: the
  // velocity error of locating an impact to event_tol (theta'' event_tol) would exceed a tenth
  // of what the impact removes ((1 - e) omega), so the tail is summed analytically from there.
  // Impacts alternate between the corners, so the lobes shrink by the geometric mean of the two
  // ratios per impact (they differ on an off-centre body, where a given e is capped).
  const double e_mean = model_.e_mean;
  // theta'' of the coming lobe, about a slipping new pivot that of slide-rock.
  const PivotDynamics about_c = rock_dynamics(model_, c, 0.0, omega, f);
  const double restoring_sticking = -side(c) * about_c.theta_ddot;
  double restoring = restoring_sticking, peak_rate = std::abs(omega);
  if (slip_velocity != 0.0) {
    PivotDynamics slipping;
    restoring = 0.0;
    if (slide_rock_dynamics(model_, c, sign_of(slip_velocity), 0.0, omega, f, slipping)) {
      restoring = -side(c) * slipping.theta_ddot;
      // While the pivot slips theta' may grow (friction tipping it), until the slip stops.
      const double slip_time = slip_velocity * slipping.pivot_acc_x < 0.0 ? -slip_velocity / slipping.pivot_acc_x : kInf;
      peak_rate += std::abs(slipping.theta_ddot) * slip_time;
    }
  }
  // A coming lobe whose amplitude theta'^2 / (2 theta''), with the pivot sticking, is below atol
  // cannot be resolved by any step: the sequence ends there (Zeno on alternating pivots, where a
  // slipping phase can feed the rotation what the impact takes, would otherwise go on forever).
  const bool lobe_unresolvable = omega != 0.0 && restoring_sticking > 0.0 &&
                                 peak_rate * peak_rate < 2.0 * restoring_sticking * atol_;
  const bool geometric_tail = omega != 0.0 && restoring > 0.0 && e_mean < 1.0;
  const double tail = geometric_tail ? 2.0 * std::abs(omega) / restoring / (1.0 - e_mean) : 0.0;
  const double resolvable = geometric_tail ? 20.0 * event_tol_ / ((1.0 - e_mean) * (1.0 - e_mean)) : 0.0;
  if ((geometric_tail && tail < std::max(opt_.zeno_tail_s, resolvable)) || lobe_unresolvable) {
    // About a slipping pivot it ends flat moving with the CG: the corner's slip velocity less
    // the rotation's part (keeping the corner's would add energy).
    if (slip_velocity != 0.0) {
      slip_velocity -= omega * rotate_derivative(0.0, model_.corner_vector(c)).x;
      if (std::abs(slip_velocity) < 1e-12) slip_velocity = 0.0;
    }
    book_impact(E_before, energy_after(0.0));
    const double t_end = std::min(t_ + tail, t_final_);
    res_.time_in_mode.rock += t_end - t_;
    t_ = t_end;
    thetad_ = 0.0;
    xd_ = slip_velocity;
    mode_ = Mode::Rock;
    record_event(EventKind::ZenoRest, Mode::Rock, old_pivot);
    const Segment s = segment();
    choose_flat(s.at(t_), slip_velocity, {});
    return;
  }
  book_impact(E_before, energy_after(omega));
  thetad_ = omega;
  const Mode before_mode = mode_;
  quiet_ = true;  // one event for the impact, with the mode it leads to
  if (omega == 0.0) {
    choose_flat(f, slip_velocity, {});
  } else {
    choose_pivot(c, 0.0, omega, slip_velocity, f, &about_c);
  }
  quiet_ = false;
  record_event(EventKind::Impact, before_mode, old_pivot);
}

// Plastic impact at corner c (its normal velocity vanishes, no rebound) with Coulomb friction on
// the impulse (plastic_impulse: Routh's two phases). Updates the CG velocity and theta'; no
// impulse when the corner does not approach the base.
void Simulation::corner_impact(Corner c, double theta, Vec2& G_vel, double& theta_dot) const {
  const Vec2 t = rotate_derivative(theta, model_.corner_vector(c));
  const Vec2 P = plastic_impulse(impact_matrix(model_, t, t), G_vel + theta_dot * t, model_.mu_s, model_.mu_k);
  G_vel = G_vel + model_.inverse_mass * P;
  theta_dot += dot(t, P) / model_.inertia_cg;
}

// Landing from flight on corner c: a plastic impact there (the corner's normal velocity
// vanishes, no rebound) with Coulomb friction on the impulse: the corner sticks if the
// tangential impulse that stops it is within mu_s times the normal one, else it slips with a
// tangential impulse mu_k P_n (docs/physics.md "Landing"). A corner that arrives with no
// normal velocity receives no impulse.
void Simulation::landing(Corner c, const Forcing& f) {
  const Kinematics before = kinematics(f);
  const double E_before = mechanical_energy(model_, before.G_disp, before.G_vel, before.theta_dot);
  ++res_.impacts;
  // Landing flat (both corners at once): the vertical velocity is lost, the horizontal kept.
  const bool flat = std::abs(theta_) < 1e-12 || side(c) * theta_ < 0.0;
  if (flat) {
    book_impact(E_before, mechanical_energy(model_, before.G_disp, {Xd_, 0.0}, 0.0));
    x_ = X_;
    pivot_ = c;
    mode_ = Mode::Rock;
    record_event(EventKind::Landing, Mode::Flight, c);
    if (!done_) choose_flat(f, Xd_, {});
    return;
  }
  const Vec2 r = model_.corner_vector(c);
  const Vec2 d = rotate(theta_, r);  // corner from the CG
  Vec2 Gv{Xd_, Yd_};
  corner_impact(c, theta_, Gv, thetad_);
  Xd_ = Gv.x;
  Yd_ = Gv.y;
  const Vec2 v_after = Gv + thetad_ * rotate_derivative(theta_, r);
  book_impact(E_before, mechanical_energy(model_, before.G_disp, Gv, thetad_));
  const Vec2 corner = Vec2{X_, model_.h + Y_} + d;
  x_ = corner.x - r.x;
  pivot_ = c;
  mode_ = Mode::Rock;
  record_event(EventKind::Landing, Mode::Flight, c);
  if (done_) return;
  choose_pivot(c, theta_, thetad_, std::abs(v_after.x) > 1e-12 ? v_after.x : 0.0, f);
}

SimulationResult Simulation::run() {
  start();
  while (!done_ && t_ < t_final_) {
    if (t_ >= t_record_end_ && mode_ == Mode::Rest) break;  // nothing moves it any more
    const Segment s = segment();
    switch (mode_) {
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
  res_.final_mode = mode_;
  res_.residual_slide = res_.final_state.x;
  res_.energy.final_j = reported_energy(k);
  const EnergyReport& e = res_.energy;
  res_.energy.balance_error_j = e.initial_j + e.input_j - e.friction_j - e.impact_j - e.final_j;
  if (!done_ && res_.message.empty()) res_.message = "reached the end of the motion";
  return std::move(res_);
}

}  // namespace

SimulationResult simulate(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
                          const SimulationOptions& options) {
  validate(body);
  validate(surface);
  validate(motion);
  validate(options);
  Simulation sim(body, surface, motion, options);
  return sim.run();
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

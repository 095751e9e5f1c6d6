#pragma once
// Internal: the recommender's simulations. A Recommender answers, for one Scene, the questions
// recommend() asks of the simulator: each motion's bounds (recommend_bounds.cpp), the direct
// checks at one friction, the confirmation of a window's edges and the friction curves
// (recommend_checks.cpp), and the base plate (recommend_plate.cpp). It counts the simulations.

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "plinth/optimizer/recommend.hpp"
#include "recommend_search.hpp"
#include "recommend_window.hpp"

namespace plinth::detail {

// mu_k = mu_s exactly makes the solver's stick-slip decision stall ("more than 1000 mode
// changes at one instant"); 1e-4 below it changes no result at the tolerances used.
inline constexpr double kMaxKineticRatio = 0.9999;

// The inputs that the sensitivity runs vary; everything a bound search needs.
struct Scene {
  RigidBody body;
  // The motions, shared and not copied: the problem's own (not owned: the problem outlives every
  // scene of its recommend() call), or a row's scaled copy. A scene per sensitivity row and
  // per round of the orientation search made the copies a quarter of a pair run's time.
  std::shared_ptr<const std::vector<GroundMotion>> motion_set;
  const std::vector<GroundMotion>& motions() const { return *motion_set; }
  double clearance_left_m = 0.0, clearance_right_m = 0.0;
  double ratio_min = 0.8, ratio_max = 0.95;
  // The safeguard criterion compares demand_factor x D with its limit: 1 for the object as it is,
  // 1 + sensitivity_step when a base plate is sized (the plate takes the rows' margin).
  double demand_factor = 1.0;
  // Two footprint profiles in one problem (an oriented pair with a depth profile): the depth
  // axis's body and, per motion, whether it runs along it (shared). Unset: every motion runs
  // with `body`.
  std::optional<RigidBody> depth_body{};
  std::shared_ptr<const std::vector<bool>> on_depth{};
  const RigidBody& body_of(std::size_t i) const { return depth_body && (*on_depth)[i] ? *depth_body : body; }
};

// groups (may be null): with groups->on_depth, the depth cases run with problem.depth_body.
Scene scene_of(const RecommendProblem& p, const MotionGroups* groups = nullptr);

// The scene on a base plate of half-width b (a square plate: it widens both profiles alike).
Scene on_base_plate(const Scene& object, double half_width_m);
// The narrowest half-width of the scene's profiles, and b_eff / (FS h) of the narrower limit.
double narrowest_half_width(const Scene& sc);
double safeguard_limit_ratio(const Scene& sc, const SafeguardCriterion& sg);

// The simulator's options for every question the recommender asks: a summary only (no
// histories, no events), stopping at an overturn, and at the first uplift when that answers it.
SimulationOptions summary_options(const SimulationOptions& base, bool stop_at_first_uplift);

// One plate half-width evaluated: its bounds, window and objective (-inf when infeasible).
struct PlateEval {
  double b = NAN;
  std::vector<MotionBounds> bounds;
  Window w;
  double margin = -kInf, objective = -kInf;
};

class Recommender {
 public:
  // groups: the problem's motions are planar cases, several to a motion (an oriented pair); the
  // requirement, the window and the counts of failing motions are then over the groups' motions,
  // while every index the Recommender returns (Window, WindowBound) stays a case's.
  Recommender(const RecommendProblem& p, const RecommendOptions& o, const MotionGroups* groups = nullptr)
      : p_(p), o_(o), groups_(groups) {}

  long simulations() const { return sims_.load(); }
  long numerical_failures() const { return failures_.load(); }
  void progress(const std::string& stage, double f);

  // The motions the requirement counts (the groups', or the problem's) and how many may fail.
  int motion_count() const;
  int allowed_failures() const;
  // The cases of each counted motion (without groups, motion i is case i alone).
  std::vector<std::vector<std::size_t>> cases_of_motions() const;
  // How many counted motions have a failing case.
  int failing_motions(const std::vector<bool>& case_fails) const;
  Window window(const std::vector<MotionBounds>& bs) const;
  bool is_harmonic(std::size_t i) const { return i < p_.harmonic.size() && p_.harmonic[i]; }

  // --- bounds per motion (recommend_bounds.cpp) ---
  // Eq. 3.2 with the apparent gravity g + a_v(t) (docs/recommend.md).
  bool enlarged_uplift(const Scene& sc, std::size_t i) const;
  // The bounds of motion i (hint: start near them; need_rigid: also a closed motion's rigid bounds).
  MotionBounds bounds(const Scene& sc, std::size_t i, const MotionBounds* hint, bool need_rigid);
  std::vector<MotionBounds> all_bounds(const Scene& sc, const std::vector<MotionBounds>* hints,
                                       const std::vector<bool>* only, const std::string& stage,
                                       bool need_rigid = false);
  // The object's bounds on a plate, reusing its clearance bounds where that is exact.
  std::vector<MotionBounds> plate_bounds(const Scene& object, const std::vector<MotionBounds>& own, const Scene& plated);
  // The largest excursions to the right (x > 0) and to the left at the low corner, m.
  std::pair<double, double> worst_slide(const Scene& sc, std::size_t i, double mu);

  // --- direct checks (recommend_checks.cpp) ---
  WindowBound confirm(const Scene& sc, double mu, int motion, Limit limit, bool upper);
  MotionCheck check(const Scene& sc, std::size_t i, double mu, SimulationResult* rock_result);
  FrictionCurve curves(const Scene& sc);

  // --- base plate (recommend_plate.cpp) ---
  // The smallest base-plate half-width in [lo, hi] that opens the window (nullopt: none does).
  std::optional<double> plate_needed(const Scene& sc, double lo, double hi);
  // The plate chosen with mu_s (nullopt: no plate in range opens the window); *evaluated counts
  // window solves.
  std::optional<std::pair<PlateEval, PlateDesign>> design_plate(const Scene& sc, int* evaluated);

 private:
  Surface rock_surface(const Scene& sc, double mu) const;
  Surface slide_surface(const Scene& sc, double mu) const;
  Surface nominal_surface(const Scene& sc, double mu) const;
  SimulationResult run(const RigidBody& body, const Surface& s, const GroundMotion& m, const SimulationOptions& so);
  Limit upper_violation(const Scene& sc, std::size_t i, double mu);
  Limit upper_violation(const SimulationResult& r) const;
  SimulationOptions slide_options() const;
  double slide_excess(const Scene& sc, const SimulationResult& r) const;
  bool slide_fails(const Scene& sc, std::size_t i, double mu);
  std::vector<double> grid() const;
  Bracket polish(const std::function<bool(double)>& fails, double ok, double fail);
  bool cannot_lift(const Scene& sc, std::size_t i) const;
  Limit geometric_closure(const Scene& sc, std::size_t i) const;
  int count_failures(const Scene& sc, double mu, bool upper);

  const RecommendProblem& p_;
  const RecommendOptions& o_;
  const MotionGroups* groups_ = nullptr;
  std::atomic<long> sims_{0};
  mutable std::atomic<long> failures_{0};
  std::mutex progress_mutex_;
};

}  // namespace plinth::detail

#pragma once
// What a recommendation's sentences say, as data: what closes the window (or keeps it shut), and
// what would open it. recommend() fills Recommendation::diagnosis; the curator's sentences
// (message, reason, remedies) are written from it by the reporting layer
// (plinth/report/recommend_text.hpp), so the optimizer composes no prose.

#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "plinth/optimizer/limit.hpp"
#include "plinth/optimizer/orientation.hpp"

namespace plinth {

// A motion as the sentences name it: an index into the problem's motions (-1: none, the search
// range), and in an orientation run the case of it (<motion>@<psi>deg_<axis>: case_name()).
struct MotionRef {
  MotionRef() = default;
  explicit MotionRef(int index, std::optional<double> psi_deg = std::nullopt,
                     FootprintAxis footprint_axis = FootprintAxis::Width)
      : motion(index), orientation_deg(psi_deg), axis(footprint_axis) {}
  int motion = -1;
  std::optional<double> orientation_deg;  // set in orientation runs only
  FootprintAxis axis = FootprintAxis::Width;
  bool operator==(const MotionRef&) const = default;
};

// Why the answer is what it is.
enum class Closure {
  Window,          // feasible: a window, bounded by `upper` above and `lower` below
  Safeguard,       // more motions than may fail are above the safeguard limit: no friction helps
  UpperAtMinimum,  // `upper` breaks `upper_limit` even at mu_s_min
  Clearance,       // where the upper limits hold (up to mu_s), `lower` slides past the clearance
  AxesApart,       // two footprint profiles: each axis has a window, but they do not overlap
};

// Which way the governing slide goes past the clearance (Both: the clearances are equal).
enum class SlideSide { Both, Left, Right };

// One thing that would open an empty window.
enum class RemedyKind {
  SafeguardPlate,  // a plate sized for the safeguard criterion (half_width_m, demand_margin, ...)
  Restraint,       // a restraint or mount that holds the object to its support
  Isolator,        // a base isolator keeping the demand ratio below demand_ratio_limit
  WiderBase,       // an upper limit broken at mu_s_min: a wider base, a restraint or an isolator
  Clearance,       // more clearance at mu_s: clearance_m (both sides), clearance_left/right_m
  BasePlate,       // the plate of half_width_m that opens the window (found by simulation)
  NoBasePlate,     // no plate up to half_width_m opens it: restrain or isolate
  WiderAxis,       // two profiles apart: a wider footprint along the axis that rocks first
};

struct Remedy {
  explicit Remedy(RemedyKind what = RemedyKind::Restraint) : kind(what) {}
  RemedyKind kind = RemedyKind::Restraint;
  double half_width_m = NAN;  // SafeguardPlate, BasePlate: the plate; NoBasePlate: the widest tried
  // SafeguardPlate: wider than base_plate.max_half_width (that bound, m), NaN when not.
  double beyond_max_half_width_m = NAN;
  double demand_margin = NAN;     // SafeguardPlate: the demand it withstands over the governing D
  MotionRef motion;               // SafeguardPlate: the motion it is sized for
  double safety_factor = NAN;     // SafeguardPlate: FS
  double sizing_step = 0.0;       // SafeguardPlate: the relative step on D and h it is sized with
  // SafeguardPlate: the window on the plate and the pad in it (NaN: no window on the plate).
  double mu_s = NAN, mu_lo = NAN, mu_hi = NAN;
  double demand_ratio_limit = NAN;  // Isolator: the D it must keep the object below
  // Clearance: needed at friction `mu_s`; the larger side, and each side.
  double clearance_m = NAN, clearance_left_m = NAN, clearance_right_m = NAN;
  bool operator==(const Remedy&) const = default;
};

struct RecommendDiagnosis {
  Closure closure = Closure::Window;
  // Window: what sets each side (motion -1: the search range). Safeguard: upper is the motion with
  // the governing D. UpperAtMinimum: upper and the limit it breaks. Clearance: upper caps the
  // friction at mu_s (-1: the search range ends there), lower slides too far.
  MotionRef upper, lower;
  Limit upper_limit = Limit::None;
  // The motions the window was found over (orientation runs: the cases of the axis that answers)
  // and how many of them must pass.
  int motions = 0;
  int required_motions = 0;
  // b_eff / (FS h) of the object as searched (Window: quoted when nothing caps the friction).
  double safeguard_limit_ratio = NAN;
  double sensitivity_step = 0.0;  // Window: the rows' relative step (0: no rows)
  // Safeguard: how many motions are above the limit, the governing D (+inf: g + a_v <= 0), b_eff,
  // FS and h of the object, and the rigid model's window when it has one.
  int motions_above_safeguard = 0;
  double demand_ratio = NAN;
  double effective_half_width_m = NAN, safety_factor = NAN, cg_height_m = NAN;
  std::optional<std::pair<double, double>> rigid_window;
  // Clearance: the best friction mu_s, the slide of `lower` there and the clearance it exceeds.
  double mu_s = NAN;
  double slide_m = NAN, clearance_m = NAN;
  SlideSide side = SlideSide::Both;
  std::vector<Remedy> remedies;  // what would open the window, in the order to read them
  // The runs that ended in a numerical failure or the event cap that the answer reports (counted
  // as breaking the limit); 0 when it reports none.
  long numerical_failures = 0;
  // Orientation runs with two profiles: the depth axis needed no search of its own (every depth
  // case was carried by the width axis); or each axis's window (width, depth) when both exist.
  bool depth_axis_carried = false;
  std::optional<std::array<std::pair<double, double>, 2>> axis_windows;
};

}  // namespace plinth

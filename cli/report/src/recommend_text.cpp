#include "plinth/report/recommend_text.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "plinth/objects/number_text.hpp"

namespace plinth::report {
namespace {

std::string motion_text(const RecommendProblem& p, const MotionRef& m) {
  if (m.motion < 0) return "-";
  const std::string& name = p.motions[static_cast<std::size_t>(m.motion)].name;
  return m.orientation_deg ? case_name(name, *m.orientation_deg, m.axis) : name;
}

// "a; or b; or c"
std::string alternatives(const std::vector<std::string>& remedies) {
  std::string s;
  for (std::size_t r = 0; r < remedies.size(); ++r) s += (r ? "; or " : "") + remedies[r];
  return s;
}

std::string axes_text(const std::array<std::pair<double, double>, 2>& w) {
  return "the width axis allows mu_s " + number_text(w[0].first, Significant{3}) + " to " + number_text(w[0].second, Significant{3}) + " and the depth axis " +
         number_text(w[1].first, Significant{3}) + " to " + number_text(w[1].second, Significant{3});
}

// The sentence of a feasible answer over one planar problem.
std::string window_message(const RecommendProblem& p, const Recommendation& r) {
  const RecommendDiagnosis& d = r.diagnosis;
  std::ostringstream msg;
  // A plate no wider than the object's narrower half-width (of either profile) changes nothing:
  // none is needed.
  double narrowest = std::min(p.body.half_width_left_m, p.body.half_width_right_m);
  if (const auto& dp = p.depth_body) narrowest = std::min({narrowest, dp->half_width_left_m, dp->half_width_right_m});
  const bool plate_widens = r.base_plate && r.base_plate->half_width_m > narrowest;
  if (r.base_plate && !plate_widens) {
    msg << "No base plate is needed (the object's own footprint gives the best margin net of plate cost): use";
  } else if (r.base_plate) {
    msg << "Mount it on a base plate of half-width " << number_text(r.base_plate->half_width_m, Significant{3}) << " m (total width "
        << number_text(2 * r.base_plate->half_width_m, Significant{3}) << " m; margin " << number_text(r.base_plate->margin, Significant{2}) << " - plate cost "
        << number_text(r.base_plate->cost, Significant{2}) << ") and use";
  } else {
    msg << "Use";
  }
  std::string above;
  if (d.upper.motion >= 0) {
    above = "motion " + motion_text(p, d.upper) + " makes it " +
            (d.upper_limit == Limit::Acceleration ? "exceed the acceleration limit" : "rock");
  } else if (p.criterion == UpliftCriterion::Safeguard) {
    above = "the search range ends; no motion reaches the safeguard limit D = " + number_text(d.safeguard_limit_ratio, Significant{3}) +
            ", so nothing lifts it at any friction";
  } else {
    above = "the search range ends";
  }
  msg << " a pad with static friction mu_s = " << number_text(r.recommended_mu_s, Significant{2}) << " (acceptable " << number_text(r.mu_lo, Significant{2})
      << " to " << number_text(r.mu_hi, Significant{2}) << "): above " << number_text(r.mu_hi, Significant{2}) << " " << above << ", below " << number_text(r.mu_lo, Significant{2})
      << " "
      << (d.lower.motion >= 0 ? "motion " + motion_text(p, d.lower) + " slides past the clearance"
                              : std::string("the search range ends"))
      << " (" << d.required_motions << " of " << d.motions << " motions required; pad scatter +-"
      << number_text(100 * p.pad.mu_s_scatter, Significant{2}) << " % included).";
  if (!r.sensitivity.empty()) {
    if (r.robust) {
      msg << " It lies inside the window of every sensitivity row (+-" << number_text(100 * d.sensitivity_step, Significant{2}) << " %).";
    } else {
      msg << " Not robust: it lies outside the window of the sensitivity row(s)";
      for (std::size_t k = 0; k < r.failing_rows.size(); ++k) msg << (k ? ", " : " ") << r.failing_rows[k];
      msg << ".";
    }
  }
  return msg.str();
}

std::string reason_text(const RecommendProblem& p, const RecommendDiagnosis& d) {
  std::ostringstream why;
  switch (d.closure) {
    case Closure::Window:
      break;
    case Closure::Safeguard:
      why << d.motions_above_safeguard << " of " << d.motions << " motions exceed the safeguard limit: motion "
          << motion_text(p, d.upper) << " has demand ratio D = max |a_h| / (g + a_v) = "
          << (std::isfinite(d.demand_ratio) ? number_text(d.demand_ratio, Significant{3})
                                            : std::string("inf (g + a_v <= 0: the base falls away)"))
          << ", above b_eff / (FS h) = " << number_text(d.safeguard_limit_ratio, Significant{3}) << " (b_eff = " << number_text(d.effective_half_width_m, Significant{3})
          << " m, FS = " << number_text(d.safety_factor, Significant{3}) << ", h = " << number_text(d.cg_height_m, Significant{3})
          << " m), so friction alone cannot keep the object from rocking";
      if (d.rigid_window) {
        why << " (the rigid model's best case, a perfectly flat rigid contact, would allow mu_s "
            << number_text(d.rigid_window->first, Significant{3}) << " to " << number_text(d.rigid_window->second, Significant{3}) << ")";
      }
      break;
    case Closure::UpperAtMinimum:
      why << "no friction in [" << number_text(p.mu_s_min, Significant{3}) << ", " << number_text(p.mu_s_max, Significant{3}) << "] keeps it from "
          << (d.upper_limit == Limit::Acceleration ? "exceeding the acceleration limit" : "rocking") << ": motion "
          << motion_text(p, d.upper) << " breaks the limit \"" << to_string(d.upper_limit)
          << "\" even at mu_s = " << number_text(d.mu_s, Significant{3});
      break;
    case Closure::Clearance:
      why << "the window is empty: above mu_s = " << number_text(d.mu_s, Significant{3}) << " "
          << (d.upper.motion >= 0
                  ? "motion " + motion_text(p, d.upper) + " breaks \"" + to_string(d.upper_limit) + "\""
                  : std::string("the search range ends"))
          << ", and at that friction motion " << motion_text(p, d.lower) << " slides " << number_text(d.slide_m, Significant{3}) << " m"
          << (d.side == SlideSide::Both ? "" : d.side == SlideSide::Right ? " to the right" : " to the left")
          << ", more than the clearance " << number_text(d.clearance_m, Significant{3}) << " m";
      break;
    case Closure::AxesApart:
      if (d.axis_windows) why << axes_text(*d.axis_windows);
      why << ": no friction serves both axes";
      break;
  }
  return why.str();
}

}  // namespace

std::string remedy_text(const RecommendProblem& p, const Remedy& r) {
  switch (r.kind) {
    case RemedyKind::SafeguardPlate: {
      std::ostringstream plate;
      plate << "a base plate of half-width at least " << number_text(r.half_width_m, Significant{3}) << " m (total width "
            << number_text(2 * r.half_width_m, Significant{3}) << " m"
            << (std::isnan(r.beyond_max_half_width_m)
                    ? std::string()
                    : ", wider than base_plate.max_half_width " + number_text(r.beyond_max_half_width_m, Significant{3}) + " m")
            << ") under the object: on it the object lifts only at a demand ratio of " << number_text(r.demand_margin, Significant{3})
            << " times motion " << motion_text(p, r.motion) << "'s (safety factor " << number_text(r.safety_factor, Significant{3})
            << (r.sizing_step > 0 ? " with the +" + number_text(100 * r.sizing_step, Significant{2}) + " % intensity and size rows"
                                  : std::string())
            << ")";
      if (!std::isnan(r.mu_lo)) {
        plate << ", and a pad with mu_s = " << number_text(r.mu_s, Significant{2}) << " (acceptable " << number_text(r.mu_lo, Significant{2}) << " to "
              << number_text(r.mu_hi, Significant{2}) << ") under the plate";
      } else {
        plate << "; on it no friction in the search range keeps the slide within the clearance, so more clearance "
                 "is needed as well";
      }
      return plate.str();
    }
    case RemedyKind::Restraint:
      return "a restraint or mount that holds the object to its support";
    case RemedyKind::Isolator:
      return "a base isolator that keeps the demand ratio the object feels below " + number_text(r.demand_ratio_limit, Significant{3});
    case RemedyKind::WiderBase:
      return "a wider base (base plate) or a restraint / base isolator: friction alone cannot prevent it";
    case RemedyKind::Clearance:
      return p.clearance_left_m == p.clearance_right_m
                 ? "a clearance of at least " + number_text(r.clearance_m, Significant{3}) + " m at mu_s = " + number_text(r.mu_s, Significant{3})
                 : "clearances of at least " + number_text(r.clearance_left_m, Significant{3}) + " m to the left and " +
                       number_text(r.clearance_right_m, Significant{3}) + " m to the right at mu_s = " + number_text(r.mu_s, Significant{3});
    case RemedyKind::BasePlate:
      return "a base plate of half-width " + number_text(r.half_width_m, Significant{3}) + " m (total width " + number_text(2 * r.half_width_m, Significant{3}) +
             " m) under the object";
    case RemedyKind::NoBasePlate:
      return "no base plate up to half-width " + number_text(r.half_width_m, Significant{3}) +
             " m opens the window: restrain the object or put it on a base isolator";
    case RemedyKind::WiderAxis:
      return "a wider footprint along the axis that rocks first (a base plate), a restraint or an isolator";
  }
  return "";
}

cli::RecommendationText recommendation_text(const RecommendProblem& p, const Recommendation& r) {
  const RecommendDiagnosis& d = r.diagnosis;
  cli::RecommendationText t;
  if (d.closure == Closure::Window) {
    if (d.axis_windows) {  // two profiles: the intersection of both axes' windows
      t.message = "Use a pad with static friction mu_s = " + number_text(r.recommended_mu_s, Significant{2}) + " (acceptable " +
                  number_text(r.mu_lo, Significant{2}) + " to " + number_text(r.mu_hi, Significant{2}) + ": " + axes_text(*d.axis_windows) +
                  ", over every orientation swept)." +
                  (r.robust ? std::string() : std::string(" Not robust over the sensitivity rows."));
    } else {
      t.message = window_message(p, r);
    }
  } else {
    t.reason = reason_text(p, d);
    for (const Remedy& rem : d.remedies) t.remedies.push_back(remedy_text(p, rem));
    t.message = (d.closure == Closure::Safeguard ? "No pad friction alone works: " : "No pad friction works: ") + t.reason;
    // Two profiles apart: the message names no remedy (the remedies list has it).
    t.message += d.closure == Closure::AxesApart ? "." : ". What would: " + alternatives(t.remedies) + ".";
  }
  if (d.numerical_failures > 0) {
    t.message += ' ' + std::to_string(d.numerical_failures);
    t.message += " simulations ended in a numerical failure and were counted as breaking the limit.";
  }
  if (d.depth_axis_carried) {
    t.message += " The depth axis needs no search of its own: at every orientation it feels a motion the width "
                 "axis feels at psi +- 90 degrees, under which neither profile can lift, so both slide alike.";
  }
  if (r.orientations) {
    t.message += " (Each motion named above is one orientation case <motion>@<psi>deg_<axis> of the " +
                 std::to_string(p.motions.size()) + " motion(s); the worst orientation of each governs.)";
  }
  return t;
}

}  // namespace plinth::report

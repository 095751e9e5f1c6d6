#pragma once
// The key tables of the cli's spec sections (see spec_keys.hpp): each is
// defined next to the parser that reads it, which rejects unknown keys from it; `plinth
// schema` (schema.cpp) writes the JSON Schema from the same tables.

#include "plinth/spec/spec_keys.hpp"

namespace plinth::cli::spec_tables {

using spec_keys::Keys;

// spec_options.cpp: `plinth simulate` (also the base of sweep and fragility specs).
const Keys& simulate_keys();  // the top level
const Keys& options_keys();   // "options"
const Keys& initial_keys();   // "initial"
const Keys& point_keys();     // "options.points[i]"
const Keys& simulate_orientations_keys();  // "orientations" (simulate, sweep, fragility: {"step"})

// recommend_spec.cpp: `plinth recommend`.
const Keys& recommend_keys();            // the top level
const Keys& recommend_options_keys();    // "options"
const Keys& clearance_keys();            // "clearance" as {"left", "right"}
const Keys& limits_keys();               // "limits"
const Keys& pad_keys();                  // "pad"
const Keys& search_range_keys();         // "pad.mu_s", "pad.mu_k_ratio", "pad.restitution": {"min", "max"}
const Keys& base_plate_keys();           // "base_plate"
const Keys& criterion_keys();            // "criterion" as an object
const Keys& footprint_loss_keys();       // "criterion.footprint_loss" as {"fraction"}
const Keys& scale_to_keys();             // "scale_to"
const Keys& orientations_keys();         // "orientations"
const Keys& catalogue_keys();            // "catalogue"
const Keys& pad_material_keys();         // "catalogue.replace[i]", "catalogue.add[i]"

// calibrate_spec.cpp: `plinth calibrate`.
const Keys& calibrate_keys();            // the top level
const Keys& calibrate_options_keys();    // "options": these and options_keys() but the output ones
const Keys& measured_keys();             // "measured[i]"
const Keys& measured_point_keys();       // "measured[i].point" as {"x", "y"}
const Keys& free_keys();                 // "free"
const Keys& free_parameter_keys();       // "free.mu_k" etc.
const Keys& window_keys();               // "window"
const Keys& filter_keys();               // "filter"

// sweep_spec.cpp, sweep_fragility.cpp: the "sweep" and "fragility" sections.
const Keys& sweep_keys();                // "sweep"
const Keys& sweep_plot_keys();           // "sweep.plots[i]"
const Keys& value_list_keys();           // a range as {"values": [...]}
const Keys& value_steps_keys();          // a range as {"from", "to", "steps", "spacing"}
const Keys& fragility_keys();            // "fragility"
const Keys& limit_state_keys();          // "fragility.limit_states[i]"
const Keys& bootstrap_keys();            // "fragility.bootstrap"

}  // namespace plinth::cli::spec_tables

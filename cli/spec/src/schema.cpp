#include "plinth/spec/schema.hpp"

#include <stdexcept>

#include "plinth/spec/spec_keys.hpp"
#include "plinth/spec/spec_tables.hpp"

namespace plinth::cli {

using nlohmann::json;
using namespace plinth::spec_keys;
using namespace plinth::cli::spec_tables;

namespace {

json def_ref(const std::string& def) { return {{"$ref", "#/$defs/" + def}}; }

// Replaces the schema of a property by `value`, keeping the table's description.
void set_property(json& object, const std::string& key, json value) {
  json& p = object.at("properties").at(key);
  if (p.contains("description") && !value.contains("description")) value["description"] = p["description"];
  p = std::move(value);
}

// The table's schema of a key that is a number or an object: the number part as the table
// says (type, range), the object part as `object`.
json number_or(const json& object_schema_of_key, json object) {
  json number = object_schema_of_key;
  number.erase("description");
  number["type"] = "number";
  return {{"anyOf", json::array({number, std::move(object)})}};
}

json array_of(json items, bool non_empty = false) {
  json a{{"type", "array"}, {"items", std::move(items)}};
  if (non_empty) a["minItems"] = 1;
  return a;
}

json numbers() { return array_of({{"type", "number"}}); }

std::string motion_def(std::string_view type, bool vertical) {
  return std::string(vertical ? "vertical_" : "motion_") + std::string(type);
}

// Motions (objects/src/spec.cpp's tables), objects and surfaces, shared by every kind.
void add_common_defs(json& defs) {
  defs["block"] = object_schema(block_keys(), "a uniform rectangular block");
  defs["body"] = object_schema(body_keys(), "a general planar rigid body");
  defs["object"] = {{"oneOf", json::array({def_ref("block"), def_ref("body")})}, {"description", "the body: \"shape\": \"block\" | \"body\""}};
  defs["surface"] = object_schema(surface_keys(), "the pad / base surface");

  json motions = json::array(), verticals = json::array();
  for (std::string_view type : motion_types()) {
    for (bool vertical : {false, true}) {
      if (vertical && (type == "default_set" || type == "pair")) continue;  // neither is one vertical channel
      json m = object_schema(motion_keys(type, vertical), std::string("\"type\": \"") + std::string(type) + "\"");
      for (const char* list : {"accel", "accel_v", "time"}) {
        if (m["properties"].contains(list)) set_property(m, list, numbers());
      }
      if (m["properties"].contains("vertical")) set_property(m, "vertical", def_ref("vertical_motion"));
      if (m["properties"].contains("components")) {
        json two = array_of(def_ref("motion"));
        two["minItems"] = two["maxItems"] = 2;
        set_property(m, "components", two);
      }
      defs[motion_def(type, vertical)] = m;
      (vertical ? verticals : motions).push_back(def_ref(motion_def(type, vertical)));
    }
  }
  defs["motion"] = {{"oneOf", motions}, {"description", "one ground motion (docs/spec.md, Motions)"}};
  defs["vertical_motion"] = {{"oneOf", verticals}, {"description", "the vertical component: any motion type but pair and default_set, no nested vertical"}};
  json set = object_schema(motion_set_keys(), "a set defined by the site hazard or a list, with an optional floor");
  set_property(set, "list", {{"anyOf", json::array({array_of(def_ref("motion"), true), {{"const", "default"}}})}});
  defs["motion_set"] = set;
  defs["motions"] = {{"anyOf", json::array({array_of(def_ref("motion"), true), {{"const", "default"}}, def_ref("motion_set")})}};

  json options = object_schema(options_keys(), "simulation options");
  set_property(options, "points", array_of(def_ref("point")));
  set_property(options, "histories", array_of({{"type", "string"}}));
  defs["options"] = options;
  defs["point"] = object_schema(point_keys(), "a body point whose absolute acceleration is tracked");
  defs["initial"] = object_schema(initial_keys(), "initial state");
}

// The object with both footprint axes (a block's depth, a body's depth_profile), as simulate,
// sweep, fragility and recommend read it (motion pairs, orientations).
json object_axes(json& defs) {
  json block = object_schema(block_axes_keys(), "a uniform rectangular block, optionally with its depth");
  json body = object_schema(body_axes_keys(), "a general planar rigid body, optionally with its depth profile");
  defs["depth_profile"] = object_schema(depth_profile_keys(), "the body's second footprint axis");
  set_property(body, "depth_profile", def_ref("depth_profile"));
  defs["block_axes"] = block;
  defs["body_axes"] = body;
  return {{"oneOf", json::array({def_ref("block_axes"), def_ref("body_axes")})}};
}

// The top level of simulate (and the base of sweep and fragility).
json simulate_top(const Keys& keys, json& defs) {
  json top = object_schema(keys);
  for (const char* k : {"surface", "motion", "motions", "options", "initial"}) {
    if (top["properties"].contains(k)) set_property(top, k, def_ref(k));
  }
  set_property(top, "object", object_axes(defs));
  defs["simulate_orientations"] = object_schema(simulate_orientations_keys(), "the orientations swept");
  set_property(top, "orientations", def_ref("simulate_orientations"));
  // Exactly one of motion and motions.
  top["oneOf"] = json::array({{{"required", {"motion"}}}, {{"required", {"motions"}}}});
  return top;
}

json recommend_schema(json& defs) {
  json top = object_schema(recommend_keys(), "a `plinth recommend` spec (docs/recommend.md)");
  for (const char* k : {"motion", "motions"}) set_property(top, k, def_ref(k));
  set_property(top, "object", object_axes(defs));
  top["oneOf"] = json::array({{{"required", {"motion"}}}, {{"required", {"motions"}}}});
  set_property(top, "clearance", number_or(top["properties"]["clearance"], def_ref("clearance")));
  defs["clearance"] = object_schema(clearance_keys(), "{\"left\", \"right\"} clearances, m");
  for (const auto& [k, table] : {std::pair{"limits", &limits_keys()}, {"scale_to", &scale_to_keys()}, {"base_plate", &base_plate_keys()},
                                 {"orientations", &orientations_keys()}}) {
    defs[k] = object_schema(*table);
    set_property(top, k, def_ref(k));
  }
  json pad = object_schema(pad_keys());
  for (const char* k : {"mu_s", "mu_k_ratio", "restitution"}) set_property(pad, k, def_ref("search_range"));
  defs["pad"] = pad;
  defs["search_range"] = object_schema(search_range_keys(), "{\"min\", \"max\"}");
  set_property(top, "pad", def_ref("pad"));
  json catalogue = object_schema(catalogue_keys());
  for (const char* k : {"replace", "add"}) set_property(catalogue, k, array_of(def_ref("pad_material")));
  defs["catalogue"] = catalogue;
  defs["pad_material"] = object_schema(pad_material_keys(), "a catalogue pad");
  set_property(top, "catalogue", def_ref("catalogue"));
  json criterion = object_schema(criterion_keys());
  set_property(criterion, "footprint_loss", number_or(criterion["properties"]["footprint_loss"], object_schema(footprint_loss_keys())));
  defs["criterion"] = criterion;
  json named{{"type", "string"}, {"enum", json::array()}};
  for (std::string_view v : key(recommend_keys(), "criterion").values) named["enum"].push_back(std::string(v));
  set_property(top, "criterion", {{"anyOf", json::array({named, def_ref("criterion")})}});
  defs["recommend_options"] = object_schema(recommend_options_keys(), "recommendation options");
  set_property(top, "options", def_ref("recommend_options"));
  return top;
}

json calibrate_schema(json& defs) {
  json top = object_schema(calibrate_keys(), "a `plinth calibrate` spec (docs/calibrate.md)");
  for (const char* k : {"object", "surface", "motion"}) set_property(top, k, def_ref(k));
  json measured = object_schema(measured_keys(), "a measured channel");
  for (const char* k : {"time", "values"}) set_property(measured, k, numbers());
  set_property(measured, "point", {{"anyOf", json::array({{{"const", "top"}}, object_schema(measured_point_keys())})}});
  defs["measured"] = measured;
  set_property(top, "measured", array_of(def_ref("measured"), true));
  json free = object_schema(free_keys(), "the parameters to fit: at least one");
  for (const Key& k : free_keys()) set_property(free, std::string(k.name), def_ref("free_parameter"));
  free["minProperties"] = 1;
  defs["free"] = free;
  defs["free_parameter"] = object_schema(free_parameter_keys(), "bounds and start of a fitted parameter");
  set_property(top, "free", def_ref("free"));
  set_property(top, "window", object_schema(window_keys()));
  set_property(top, "filter", object_schema(filter_keys()));
  json options = object_schema(calibrate_options_keys(), "calibration and simulation options");
  defs["calibrate_options"] = options;
  set_property(top, "options", def_ref("calibrate_options"));
  return top;
}

// A sweep axis or the fragility levels: a list, {"values": [...]} or {"from", "to", "steps"}.
json value_range(json values) {
  json list = object_schema(value_list_keys());
  set_property(list, "values", array_of(values, true));
  return {{"anyOf", json::array({array_of(values, true), list, object_schema(value_steps_keys())})}};
}

json sweep_schema(json& defs) {
  json top = simulate_top(simulate_keys(), defs);
  top["description"] = "a `plinth sweep` spec: a simulate spec and a \"sweep\" section (docs/sweep.md)";
  json sweep = object_schema(sweep_keys());
  const json scalar{{"type", json::array({"number", "string", "boolean"})}};
  json listed = object_schema(value_list_keys());
  set_property(listed, "values", array_of(scalar, true));
  json steps = object_schema(value_steps_keys());
  for (json* item : {&listed, &steps}) {
    (*item)["properties"]["path"] = {{"anyOf", json::array({{{"type", "string"}}, array_of({{"type", "string"}}, true)})}};
    (*item)["required"].push_back("path");
  }
  set_property(sweep, "grid", {{"anyOf", json::array({{{"type", "object"}, {"minProperties", 1}, {"additionalProperties", value_range(scalar)}},
                                                      array_of({{"anyOf", json::array({listed, steps})}}, true)})}});
  set_property(sweep, "outputs", array_of({{"type", "string"}}, true));
  set_property(sweep, "plots", array_of(object_schema(sweep_plot_keys())));
  defs["sweep"] = sweep;
  top["properties"]["sweep"] = def_ref("sweep");
  top["required"].push_back("sweep");
  return top;
}

json fragility_schema(json& defs) {
  json top = simulate_top(simulate_keys(), defs);
  top["description"] = "a `plinth fragility` spec: a simulate spec and a \"fragility\" section (docs/sweep.md)";
  json f = object_schema(fragility_keys());
  set_property(f, "levels", value_range({{"type", "number"}, {"exclusiveMinimum", 0}}));
  json state = object_schema(limit_state_keys(), "a limit state");
  set_property(state, "clearance", number_or(state["properties"]["clearance"], def_ref("clearance")));
  defs["clearance"] = object_schema(clearance_keys(), "{\"left\", \"right\"} clearances, m");
  set_property(f, "limit_states", array_of(state, true));
  set_property(f, "bootstrap", object_schema(bootstrap_keys()));
  defs["fragility"] = f;
  top["properties"]["fragility"] = def_ref("fragility");
  top["required"].push_back("fragility");
  return top;
}

}  // namespace

json spec_schema(std::string_view kind) {
  json defs = json::object();
  add_common_defs(defs);
  json top;
  if (kind == "simulate") {
    top = simulate_top(simulate_keys(), defs);
    top["description"] = "a `plinth simulate` spec (docs/spec.md)";
  } else if (kind == "recommend") {
    top = recommend_schema(defs);
  } else if (kind == "calibrate") {
    top = calibrate_schema(defs);
  } else if (kind == "sweep") {
    top = sweep_schema(defs);
  } else if (kind == "fragility") {
    top = fragility_schema(defs);
  } else {
    throw std::invalid_argument("unknown spec kind \"" + std::string(kind) +
                                "\"; accepted: simulate, recommend, calibrate, sweep, fragility");
  }
  json schema{{"$schema", "https://json-schema.org/draft/2020-12/schema"},
              {"title", "plinth " + std::string(kind) + " spec, plinth " PLINTH_VERSION}};
  schema.update(top);
  schema["$defs"] = std::move(defs);
  return schema;
}

}  // namespace plinth::cli

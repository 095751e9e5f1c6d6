#include "plinth/spec/simulate_json.hpp"

#include "plinth/spec/result_json.hpp"

namespace plinth::cli {

namespace {

// The "orientation" block of a motion's summary: the governing orientation and axis, and both
// axes' summaries at that orientation (docs/spec.md "Two horizontal components").
nlohmann::ordered_json orientation_json(const OrientedResult& o, const SimulateSpec& spec) {
  nlohmann::ordered_json j;
  j["orientation_deg"] = o.orientation_deg;
  j["axis"] = to_string(o.axis);
  j["swept"] = !spec.placement.fixed_deg.has_value();
  j["orientations"] = o.orientations;
  j["width"] = summary_json(o.width, spec.options.points, o.axis == FootprintAxis::Width && spec.options.record_events);
  j["depth"] = summary_json(o.depth, spec.options.points, o.axis == FootprintAxis::Depth && spec.options.record_events);
  return j;
}

}  // namespace

nlohmann::ordered_json simulation_summary_json(const SimulateSpec& spec, const std::vector<SimulationResult>& results,
                                               const std::vector<OrientedResult>* orientations) {
  nlohmann::ordered_json summary;
  if (spec.motion_list) {
    summary["motions"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < results.size(); ++i) {
      nlohmann::ordered_json entry = {{"name", spec.motions[i].name}};
      entry.update(summary_json(results[i], spec.options.points, spec.options.record_events));
      if (orientations) entry["orientation"] = orientation_json((*orientations)[i], spec);
      summary["motions"].push_back(std::move(entry));
    }
  } else {
    summary = summary_json(results.front(), spec.options.points, spec.options.record_events);
    if (orientations) summary["orientation"] = orientation_json(orientations->front(), spec);
  }
  return summary;
}

}  // namespace plinth::cli

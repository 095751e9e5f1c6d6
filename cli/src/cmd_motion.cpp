#include "cmd_motion.hpp"

#include <iostream>

#include "output.hpp"
#include "plinth/objects/intensity.hpp"
#include "plinth/objects/spec.hpp"
#include "spec_options.hpp"

namespace plinth::cli {

int run_motion_info(const MotionInfoCommand& cmd) {
  nlohmann::ordered_json out;
  if (cmd.input.extension() == ".json") {
    const nlohmann::json spec = read_json_file(cmd.input);
    json_fields::require_object(spec, "spec");
    // The same top-level keys as simulate, so that a typo is caught here too; only the
    // motion part is needed.
    json_fields::reject_unknown_keys(spec, "", simulate_spec_keys());
    const auto base = cmd.input.parent_path().empty() ? std::filesystem::path(".") : cmd.input.parent_path();
    const auto motions = parse_motions(spec, base);
    if (spec.contains("motions")) {
      out["motions"] = nlohmann::ordered_json::array();
      for (const auto& m : motions) out["motions"].push_back(intensity_json(m, intensity_measures(m)));
    } else {
      out = intensity_json(motions.front(), intensity_measures(motions.front()));
    }
  } else {
    // A record file: reuse the spec layer so that errors read the same way.
    nlohmann::json record = {{"type", "record"}, {"path", std::filesystem::absolute(cmd.input).string()},
                             {"format", cmd.format}, {"scale", cmd.scale}};
    if (cmd.units) record["units"] = *cmd.units;
    const auto motions = parse_motion(record, ".", "record");
    out = intensity_json(motions.front(), intensity_measures(motions.front()));
  }
  std::cout << out.dump(2) << "\n" << std::flush;
  return 0;
}

}  // namespace plinth::cli

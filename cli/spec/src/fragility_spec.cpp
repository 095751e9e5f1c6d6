// The `plinth fragility` spec (docs/sweep.md): a simulate spec plus "fragility".
#include "plinth/spec/fragility_spec.hpp"

#include <cmath>
#include <cstdint>
#include <set>

#include "plinth/optimizer/memory.hpp"
#include "plinth/spec/input_checks.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/spec/spec_tables.hpp"
#include "plinth/spec/sweep_spec.hpp"

namespace plinth::cli {

using nlohmann::json;
using namespace plinth::json_fields;
using namespace plinth::spec_keys;
namespace ranges = plinth::fragility_ranges;

namespace spec_tables {

const Keys& fragility_keys() {
  static const Keys keys{
      {.name = "measure", .type = kString, .values = {"pga", "pgv", "sa", "ag"}, .about = "intensity measure; default pga"},
      with_range({.name = "period", .type = kNumber, .unit = "s", .about = "for sa"}, ranges::kSaPeriod),
      with_range({.name = "damping", .type = kNumber, .about = "for sa; default 0.05"}, ranges::kSaDamping),
      {.name = "levels", .type = kArray | kObject, .required = true, .about = "intensity levels, a list or {\"from\", \"to\", \"steps\"}"},
      {.name = "units", .type = kString, .required = true, .values = {"g", "m/s2", "cm/s2", "m/s", "cm/s"}},
      {.name = "limit_states", .type = kArray},
      with_range({.name = "confidence", .type = kNumber}, ranges::kConfidence),
      {.name = "bootstrap", .type = kObject},
  };
  return keys;
}

const Keys& limit_state_keys() {
  static const Keys keys{
      {.name = "name", .type = kString},
      {.name = "kind", .type = kString, .required = true, .values = {"uplift", "theta_over_alpha", "overturn", "slide"}},
      with_range({.name = "threshold", .type = kNumber, .about = "theta/alpha, for theta_over_alpha"}, ranges::kThreshold),
      with_range({.name = "clearance", .type = kNumber | kObject, .unit = "m", .about = "for slide; or {\"left\", \"right\"}"},
                 ranges::kClearance),
  };
  return keys;
}

const Keys& bootstrap_keys() {
  static const Keys keys{
      with_range({.name = "samples", .type = kInteger, .required = true}, ranges::kBootstrapSamples),
      with_range({.name = "seed", .type = kInteger}, ranges::kBootstrapSeed),
  };
  return keys;
}

}  // namespace spec_tables

FragilitySpec parse_fragility_spec(const json& spec, const std::filesystem::path& base_dir) {
  if (!spec.is_object()) throw SpecError("", "a fragility spec must be a JSON object {...} at the top level");
  if (!spec.contains("fragility")) throw SpecError("fragility", "is required: {\"measure\", \"levels\", \"units\", ...}");
  json base = spec;
  base.erase("fragility");
  FragilitySpec out;
  out.hash = spec_hash(spec);
  out.sim = parse_simulate_spec(base, base_dir);
  const std::string path = "fragility";
  const json& f = require_object(spec.at("fragility"), path);
  reject_unknown_keys(f, path, spec_tables::fragility_keys());
  FragilityOptions& o = out.options;
  const std::string measure = f.contains("measure") ? get_string(f, "measure", path) : "pga";
  const auto measure_kind = from_string<IntensityKind>(measure);
  if (!measure_kind) throw SpecError(join(path, "measure"), "unknown value \"" + measure + "\"; accepted: " + quoted_names<IntensityKind>());
  o.measure.kind = *measure_kind;
  if (o.measure.kind == IntensityKind::SiteAg) {
    // The site's own a_g: every record of a site set (and its floor motion) is linear in it.
    const bool site = base.contains("motions") && base.at("motions").is_object() && base.at("motions").contains("site") &&
                      base.at("motions").at("site").is_object() && base.at("motions").at("site").contains("ag_g");
    if (!site) {
      throw SpecError(join(path, "measure"), "\"ag\" needs a site-defined set with an a_g: \"motions\": {\"site\": "
                                             "{\"code\": \"EC8\", \"ag_g\": ...}}");
    }
    o.measure.site_ag_mps2 = base.at("motions").at("site").at("ag_g").get<double>() * kStandardGravity;
  }
  if (o.measure.kind == IntensityKind::Sa) {
    o.measure.period_s = get_positive(f, "period", path);
    o.measure.damping = get_number_or(f, "damping", path, 0.05);
    if (!ranges::kSaDamping.contains(o.measure.damping)) throw SpecError(join(path, "damping"), "must be in [0, 1)");
  } else if (f.contains("period") || f.contains("damping")) {
    throw SpecError(join(path, f.contains("period") ? "period" : "damping"), "only applies to \"measure\": \"sa\"");
  }
  if (!f.contains("levels")) throw SpecError(join(path, "levels"), "is required: a list or {\"from\", \"to\", \"steps\"}");
  for (std::size_t i = 0; const json& v : parse_range(f.at("levels"), join(path, "levels"))) {
    if (!v.is_number() || !ranges::kLevel.contains(v.get<double>())) {
      throw SpecError(join(path, "levels") + "[" + std::to_string(i) + "]", "must be a positive number");
    }
    out.levels.push_back(v.get<double>());
    ++i;
  }
  out.units = get_string(f, "units", path);
  double factor = 0;
  if (o.measure.kind == IntensityKind::Pgv) {
    if (out.units == "m/s") factor = 1.0;
    else if (out.units == "cm/s") factor = 0.01;
    else throw SpecError(join(path, "units"), "unknown units \"" + out.units + "\" for pgv; accepted: \"m/s\", \"cm/s\"");
  } else {
    if (out.units == "g") factor = out.sim.options.gravity_mps2;  // the run's g, as for the motions
    else if (out.units == "m/s2") factor = 1.0;
    else if (out.units == "cm/s2") factor = 0.01;
    else throw SpecError(join(path, "units"), "unknown units \"" + out.units + "\"; accepted: \"g\", \"m/s2\", \"cm/s2\"");
  }
  for (double l : out.levels) o.levels.push_back(l * factor);

  if (f.contains("limit_states")) {
    const json& ls = f.at("limit_states");
    const std::string lp = join(path, "limit_states");
    if (!ls.is_array() || ls.empty()) throw SpecError(lp, "must be a non-empty list of {\"kind\", ...}");
    std::set<std::string> names;
    for (std::size_t i = 0; i < ls.size(); ++i) {
      const std::string p = lp + "[" + std::to_string(i) + "]";
      require_object(ls[i], p);
      reject_unknown_keys(ls[i], p, spec_tables::limit_state_keys());
      LimitState s;
      const std::string kind = get_string(ls[i], "kind", p);
      const auto limit = from_string<LimitKind>(kind);
      if (!limit) {
        throw SpecError(join(p, "kind"), "unknown value \"" + kind + "\"; accepted: " + quoted_names<LimitKind>());
      }
      s.kind = *limit;
      if (s.kind == LimitKind::ThetaOverAlpha) {
        s.threshold = get_positive(ls[i], "threshold", p);
      } else if (s.kind == LimitKind::Slide) {
        // As recommend's clearance: one value, or {"left", "right"} for the signed slide
        // (x > 0 to the right), the motions' polarity taken as given.
        const json* c = ls[i].contains("clearance") ? &ls[i].at("clearance") : nullptr;
        if (c && c->is_object()) {
          const std::string cp = join(p, "clearance");
          reject_unknown_keys(*c, cp, spec_tables::clearance_keys());
          s.threshold = get_positive(*c, "right", cp);
          s.threshold_left = get_positive(*c, "left", cp);
        } else {
          s.threshold = get_positive(ls[i], "clearance", p);
        }
      }
      if (s.kind != LimitKind::ThetaOverAlpha && ls[i].contains("threshold")) throw SpecError(join(p, "threshold"), "only applies to \"theta_over_alpha\"");
      if (s.kind != LimitKind::Slide && ls[i].contains("clearance")) throw SpecError(join(p, "clearance"), "only applies to \"slide\"");
      s.name = ls[i].contains("name") ? get_string(ls[i], "name", p) : kind;
      if (!names.insert(s.name).second) throw SpecError(join(p, "name"), "\"" + s.name + "\" is used twice; give each limit state a \"name\"");
      o.limit_states.push_back(s);
    }
  } else {
    o.limit_states = {{"uplift", LimitKind::Uplift, 0.0}, {"overturn", LimitKind::Overturn, 0.0}};
  }
  if (f.contains("confidence")) {
    o.fit.confidence = get_number(f, "confidence", path);
    if (!ranges::kConfidence.contains(o.fit.confidence)) throw SpecError(join(path, "confidence"), "must be in (0, 1), e.g. 0.95");
  }
  if (f.contains("bootstrap")) {
    const std::string bp = join(path, "bootstrap");
    const json& b = require_object(f.at("bootstrap"), bp);
    reject_unknown_keys(b, bp, spec_tables::bootstrap_keys());
    const double n = get_number(b, "samples", bp), seed = get_number_or(b, "seed", bp, 1);
    if (n != std::floor(n) || !ranges::kBootstrapSamples.contains(n)) throw SpecError(join(bp, "samples"), "must be a whole number in [1, 1e6]");
    if (seed != std::floor(seed) || !ranges::kBootstrapSeed.contains(seed)) throw SpecError(join(bp, "seed"), "must be a whole number >= 0");
    o.bootstrap_samples = static_cast<int>(n);
    o.bootstrap_seed = static_cast<std::uint64_t>(seed);
  }
  // Refused before the first run when the runs' table and the records' copies cannot fit.
  check_memory_estimate(fragility_memory(out.sim.motions, out.levels.size(), o.limit_states.size(), hardware_threads()),
                        "the " + std::to_string(out.sim.motions.size()) + " records x " + std::to_string(out.levels.size()) +
                            " levels");
  return out;
}

}  // namespace plinth::cli

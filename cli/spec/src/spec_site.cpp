// JSON of the floor and site-hazard parts of a motion spec (spec.hpp; docs/spec.md). Kept
// beside spec.cpp so that the motion parsers there stay as they were.
#include <cmath>

#include "plinth/spec/spec.hpp"
#include "plinth/objects/motion_pair.hpp"

namespace plinth {

using nlohmann::json;
using namespace json_fields;

namespace {

double damping_ratio(const json& j, const std::string& key, const std::string& path, double fallback) {
  const double z = get_number_or(j, key, path, fallback);
  if (!(z >= 0.0 && z < 1.0)) throw SpecError(join(path, key), "must be a damping ratio in [0, 1), got " + num(z));
  return z;
}

int whole_number(const json& j, const std::string& key, const std::string& path, int fallback, int lo, int hi) {
  if (!j.contains(key)) return fallback;
  const json& v = j.at(key);
  if (!v.is_number_integer() || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi) {
    throw SpecError(join(path, key), "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v.get<std::int64_t>());
}

Envelope parse_envelope(const json& j, const std::string& path) {
  require_object(j, path);
  Envelope e;
  const std::string shape = j.contains("shape") ? get_string(j, "shape", path) : "trapezoidal";
  const auto named = from_string<EnvelopeShape>(shape);
  if (!named) {
    throw SpecError(join(path, "shape"), "unknown envelope \"" + shape + "\"; accepted: " + quoted_names<EnvelopeShape>());
  }
  if (*named == EnvelopeShape::Trapezoidal) {
    reject_unknown_keys(j, path, {"shape", "rise", "strong", "decay"});
    e.rise_s = get_non_negative_or(j, "rise", path, e.rise_s);
    e.strong_s = j.contains("strong") ? get_positive(j, "strong", path) : e.strong_s;
    e.decay_s = get_non_negative_or(j, "decay", path, e.decay_s);
  } else {
    reject_unknown_keys(j, path, {"shape", "duration", "epsilon", "eta"});
    e.shape = EnvelopeShape::SaragoniHart;
    e.duration_s = j.contains("duration") ? get_positive(j, "duration", path) : e.duration_s;
    e.epsilon = get_number_or(j, "epsilon", path, e.epsilon);
    e.eta = get_number_or(j, "eta", path, e.eta);
    if (!(e.epsilon > 0.0 && e.epsilon < 1.0)) throw SpecError(join(path, "epsilon"), "must be in (0, 1)");
    if (!(e.eta > 0.0 && e.eta < 1.0)) throw SpecError(join(path, "eta"), "must be in (0, 1)");
  }
  return e;
}

PeriodBand parse_band(const json& j, const std::string& path, PeriodBand band) {
  require_object(j, path);
  reject_unknown_keys(j, path, {"min", "max", "points"});
  band.min_s = j.contains("min") ? get_positive(j, "min", path) : band.min_s;
  band.max_s = j.contains("max") ? get_positive(j, "max", path) : band.max_s;
  if (!(band.max_s > band.min_s)) {
    throw SpecError(join(path, "max"), num(band.max_s) + " s is not above min " + num(band.min_s) + " s");
  }
  band.points = whole_number(j, "points", path, band.points, 2, 1000);
  return band;
}

}  // namespace

FloorSpec parse_floor(const json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j, path, {"z_over_h", "height", "building_height", "building_period", "damping", "modes", "support", "tail"});
  FloorSpec f;
  const bool has_ratio = j.contains("z_over_h"), has_height = j.contains("height") || j.contains("building_height");
  if (has_ratio == has_height) {
    throw SpecError(path, std::string(has_ratio ? "both" : "neither") +
                              " of \"z_over_h\" (the floor's height over the building's) and \"height\" with "
                              "\"building_height\" (m) given; give exactly one");
  }
  if (has_ratio) {
    f.z_over_h = get_number(j, "z_over_h", path);
  } else {
    const double z = get_non_negative_or(j, "height", path, 0.0), H = get_positive(j, "building_height", path);
    if (!j.contains("height")) throw SpecError(join(path, "height"), "is required with \"building_height\" (m above the base)");
    if (z > H) throw SpecError(join(path, "height"), num(z) + " m is above the building's height " + num(H) + " m");
    f.z_over_h = z / H;
  }
  if (!(f.z_over_h >= 0.0 && f.z_over_h <= 1.0)) {
    throw SpecError(join(path, "z_over_h"), "must be in [0, 1] (0 = ground floor, 1 = roof), got " + num(f.z_over_h));
  }
  const double damping = damping_ratio(j, "damping", path, 0.05);
  const json* modes = j.contains("modes") ? &j.at("modes") : nullptr;
  if (modes && modes->is_array()) {
    if (j.contains("building_period")) {
      throw SpecError(join(path, "building_period"), "is the first entry of \"modes\" when modes are listed; give it there");
    }
    if (modes->empty()) throw SpecError(join(path, "modes"), "is an empty list; give at least one mode");
    for (std::size_t i = 0; i < modes->size(); ++i) {
      const std::string mp = index_path(join(path, "modes"), i);
      const json& m = require_object((*modes)[i], mp);
      reject_unknown_keys(m, mp, {"period", "damping", "participation"});
      BuildingMode mode{get_positive(m, "period", mp), damping_ratio(m, "damping", mp, damping), std::nullopt};
      if (m.contains("participation")) mode.participation_times_shape = get_number(m, "participation", mp);
      f.modes.push_back(mode);
    }
  } else {
    if (!j.contains("building_period")) {
      throw SpecError(join(path, "building_period"), "is required (T_1 of the building, s), or list \"modes\"");
    }
    const int n = modes ? whole_number(j, "modes", path, 1, 1, 50) : 1;
    f.modes = shear_building_modes(get_positive(j, "building_period", path), damping, n);
  }
  if (j.contains("support")) {
    const std::string sp = join(path, "support");
    const json& s = require_object(j.at("support"), sp);
    reject_unknown_keys(s, sp, {"period", "damping"});
    f.support = FlexibleSupport{get_positive(s, "period", sp), damping_ratio(s, "damping", sp, 0.05)};
  }
  if (j.contains("tail")) f.tail_s = get_non_negative_or(j, "tail", path, 0.0);
  return f;
}

TargetSpectrum parse_target_spectrum(const json& j, const std::string& path) {
  require_object(j, path);
  TargetSpectrum t;
  const std::string code = get_string(j, "code", path);
  const auto named = from_string<DesignCode>(code);
  if (!named) throw SpecError(join(path, "code"), "unknown code \"" + code + "\"; accepted: " + quoted_names<DesignCode>());
  t.code = *named;
  if (t.code == DesignCode::EC8) {
    t.ec8.agr_mps2 = get_positive(j, "ag_g", path) * kStandardGravity;
    const std::string ground = get_string(j, "ground_type", path);
    if (ground.size() != 1 || ground[0] < 'A' || ground[0] > 'E') {
      throw SpecError(join(path, "ground_type"), "\"" + ground + "\" is not an EN 1998-1 ground type; accepted: \"A\" ... \"E\"");
    }
    t.ec8.ground_type = ground[0];
    t.ec8.type = whole_number(j, "spectrum_type", path, 1, 1, 2);
    t.ec8.importance_factor = j.contains("importance_factor") ? get_positive(j, "importance_factor", path) : 1.0;
    t.ec8.damping = damping_ratio(j, "damping", path, 0.05);
  } else if (t.code == DesignCode::ASCE7) {
    t.asce7 = {get_positive(j, "S_DS", path), get_positive(j, "S_D1", path), get_positive(j, "T_L", path)};
    if (j.contains("damping") && get_number(j, "damping", path) != 0.05) {
      throw SpecError(join(path, "damping"), "the ASCE 7 spectrum is defined for 5 % damping only");
    }
  } else {
    const std::string tp = join(path, "table");
    const double factor = acceleration_units(j, path, "table");
    if (!j.contains("table") || !j.at("table").is_array()) throw SpecError(tp, "is required: a list of [T (s), Sa] pairs");
    const json& rows = j.at("table");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::string rp = index_path(tp, i);
      if (!rows[i].is_array() || rows[i].size() != 2 || !rows[i][0].is_number() || !rows[i][1].is_number()) {
        throw SpecError(rp, "must be a pair [T (s), Sa]");
      }
      t.table.points.push_back({rows[i][0].get<double>(), rows[i][1].get<double>() * factor});
    }
    if (j.contains("damping") && get_number(j, "damping", path) != 0.05) {
      throw SpecError(join(path, "damping"), "a table is taken as 5 %-damped; other damping is not supported");
    }
  }
  try {
    validate(t);
  } catch (const std::invalid_argument& e) {
    throw SpecError(path, e.what());
  }
  return t;
}

MotionSet parse_site(const json& j, const std::filesystem::path& base_dir, const std::string& path,
                     double gravity_mps2) {
  require_object(j, path);
  static const std::vector<std::string> spectrum_keys{"code", "ag_g", "ground_type", "spectrum_type", "importance_factor",
                                                      "damping", "S_DS", "S_D1", "T_L", "table", "units"};
  std::vector<std::string> keys = spectrum_keys;
  const bool scaling = j.contains("scale_records");
  if (scaling) {
    keys.insert(keys.end(), {"scale_records", "band"});
  } else {
    keys.insert(keys.end(), {"records", "seed", "dt", "envelope", "band", "iterations", "tolerance", "pairs"});
  }
  reject_unknown_keys(j, path, keys);
  MotionSet set;
  SiteSummary site;
  site.target = parse_target_spectrum(j, path);
  PeriodBand band;
  if (site.target.code == DesignCode::Table) {  // default: the table's range where it is inside the usual band
    band.min_s = std::max(band.min_s, site.target.table.points.front().first);
    band.max_s = std::min(band.max_s, site.target.table.points.back().first);
  }
  if (j.contains("band")) band = parse_band(j.at("band"), join(path, "band"), band);
  if (site.target.code == DesignCode::EC8 && band.max_s > 4.0) {
    throw SpecError(join(path, "band.max"), "EN 1998-1 defines the elastic spectrum up to 4 s, got " + num(band.max_s));
  }
  if (site.target.code == DesignCode::Table &&
      (band.min_s < site.target.table.points.front().first || band.max_s > site.target.table.points.back().first)) {
    throw SpecError(join(path, "band"), "must lie inside the table's periods [" + num(site.target.table.points.front().first) +
                                            ", " + num(site.target.table.points.back().first) + "] s");
  }
  site.band = band;
  try {
    if (scaling) {
      site.method = "scaled";
      const std::string rp = join(path, "scale_records");
      const json& list = j.at("scale_records");
      if (!list.is_array() || list.empty()) throw SpecError(rp, "must be a non-empty list of motion objects");
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (list[i].is_object() && list[i].contains("floor")) {
          throw SpecError(join(index_path(rp, i), "floor"), "records scaled to a site spectrum are ground motions; put "
                                                            "\"floor\" on the set (\"motions\": {\"site\": ..., \"floor\": ...})");
        }
        for (auto& m : parse_motion(list[i], base_dir, index_path(rp, i), nullptr, gravity_mps2)) {
          set.motions.push_back(std::move(m));
        }
      }
      site.scale_factors = scale_factors_to_target(set.motions, site.target, band);
      for (std::size_t i = 0; i < set.motions.size(); ++i) set.motions[i] = scaled(std::move(set.motions[i]), site.scale_factors[i]);
    } else {
      site.method = "synthetic";
      CompatibleRecordsOptions o;
      o.target = site.target;
      o.band = band;
      o.count = whole_number(j, "records", path, o.count, 1, 100);
      if (j.contains("seed")) {
        const json& s = j.at("seed");
        if (!s.is_number_integer() || s.get<std::int64_t>() < 0) throw SpecError(join(path, "seed"), "must be a non-negative integer");
        o.seed = s.get<std::uint64_t>();
      }
      if (j.contains("dt")) o.dt_s = get_positive(j, "dt", path);
      if (j.contains("envelope")) o.envelope = parse_envelope(j.at("envelope"), join(path, "envelope"));
      o.iterations = whole_number(j, "iterations", path, o.iterations, 0, 1000);
      if (j.contains("tolerance")) o.tolerance = get_positive(j, "tolerance", path);
      if (j.contains("pairs")) {  // two horizontal components per record, correlated by rho
        const std::string pp = join(path, "pairs");
        const json& p = require_object(j.at("pairs"), pp);
        reject_unknown_keys(p, pp, {"correlation"});
        const double rho = get_number_or(p, "correlation", pp, 0.0);
        if (!(std::abs(rho) <= 1.0)) throw SpecError(join(pp, "correlation"), num(rho) + " is outside [-1, 1]");
        o.pair_correlation = rho;
      }
      set.motions = compatible_records(o);
    }
    site.compliance = spectrum_compliance(set.motions, site.target, band);
    if (!set.motions.empty() && set.motions.front().is_pair()) {
      std::vector<GroundMotion> second;
      for (const GroundMotion& m : set.motions) second.push_back(second_component(m));
      site.second_compliance = spectrum_compliance(second, site.target, band);
    }
  } catch (const std::invalid_argument& e) {
    throw SpecError(path, e.what());
  }
  set.site = std::move(site);
  return set;
}

}  // namespace plinth

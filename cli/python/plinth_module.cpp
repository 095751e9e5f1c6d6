// `import plinth`: the simulator and the optimisation commands on Python dicts (docs/python.md).
// Each function reads its spec with the CLI's own parser (the same checks, the same JSON-path
// messages) and returns the CLI's own JSON result as a dict, so that a notebook and
// `plinth <command> spec.json` give the same answer. Time histories come back as numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cmd_calibrate.hpp"
#include "cmd_recommend.hpp"
#include "cmd_simulate.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/optimizer/batch.hpp"
#include "plinth/spec/provenance.hpp"
#include "plinth/spec/schema.hpp"
#include "plinth/spec/spec_options.hpp"
#include "plinth/spec/sweep_run.hpp"
#include "plinth/spec/sweep_spec.hpp"

namespace py = pybind11;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// --- Python -> JSON: dicts, lists, tuples, numpy arrays and scalars, str, bool, None -----

json to_json(const py::handle& h, const std::string& path);

std::string key_path(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

json to_json(const py::handle& h, const std::string& path) {
  if (h.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
  if (py::isinstance<py::int_>(h)) return h.cast<long long>();
  if (py::isinstance<py::float_>(h)) return h.cast<double>();
  if (py::isinstance<py::str>(h)) return h.cast<std::string>();
  if (py::isinstance<py::dict>(h)) {
    json out = json::object();
    for (const auto& [k, v] : h.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) {
        throw plinth::SpecError(path, "has a key " + py::repr(k).cast<std::string>() + " that is not a string");
      }
      const std::string name = k.cast<std::string>();
      out[name] = to_json(v, key_path(path, name));
    }
    return out;
  }
  if (py::isinstance<py::array>(h)) {
    // Any numeric array, e.g. the samples of an inline motion: flattened to a list of numbers.
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
    if (!a) throw plinth::SpecError(path, "is an array that does not convert to numbers");
    json out = json::array();
    const double* data = a.data();
    for (py::ssize_t i = 0; i < a.size(); ++i) out.push_back(data[i]);
    return out;
  }
  if (py::isinstance<py::list>(h) || py::isinstance<py::tuple>(h)) {
    json out = json::array();
    std::size_t i = 0;
    for (const auto& v : h) out.push_back(to_json(v, plinth::json_fields::index_path(path, i++)));
    return out;
  }
  // numpy scalars (np.float64 is a float already; np.int64, np.float32, np.bool_ are not).
  if (py::hasattr(h, "dtype") && py::hasattr(h, "item")) return to_json(h.attr("item")(), path);
  throw plinth::SpecError(path, "has a value of Python type " + py::str(h.get_type().attr("__name__")).cast<std::string>() +
                                    " that JSON cannot hold; use dict, list, str, int, float, bool, None or a numpy array");
}

json spec_json(const py::dict& spec) { return to_json(spec, ""); }

// --- JSON -> Python --------------------------------------------------------------------

py::object to_python(const ordered_json& j) {
  switch (j.type()) {
    case ordered_json::value_t::null: return py::none();
    case ordered_json::value_t::boolean: return py::bool_(j.get<bool>());
    case ordered_json::value_t::number_integer: return py::int_(j.get<long long>());
    case ordered_json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case ordered_json::value_t::number_float: return py::float_(j.get<double>());
    case ordered_json::value_t::string: return py::str(j.get<std::string>());
    case ordered_json::value_t::array: {
      py::list out;
      for (const auto& v : j) out.append(to_python(v));
      return out;
    }
    case ordered_json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = to_python(v);
      return out;
    }
    default: return py::none();
  }
}

// {"t": array, "theta": array, ...}: one numpy array per history column.
py::dict history_dict(const plinth::History& h) {
  py::dict out;
  for (std::size_t c = 0; c < h.names.size(); ++c) {
    const auto& col = h.columns[c];
    py::array_t<double> a(static_cast<py::ssize_t>(col.size()));
    std::copy(col.begin(), col.end(), a.mutable_data());
    out[py::str(h.names[c])] = std::move(a);
  }
  return out;
}

std::filesystem::path folder(const std::string& base_dir) { return base_dir.empty() ? "." : base_dir; }

// --- the commands ------------------------------------------------------------------------

py::dict simulate(const py::dict& spec_dict, const std::string& base_dir, int threads) {
  const json j = spec_json(spec_dict);
  plinth::cli::SimulateSpec spec;
  std::vector<plinth::SimulationResult> results;
  std::vector<plinth::OrientedResult> orientations;  // a pair, a depth or a placement: as `plinth simulate`
  {
    py::gil_scoped_release release;  // parsing reads record files; the runs take the time
    spec = plinth::cli::parse_simulate_spec(j, folder(base_dir));
    if (plinth::cli::is_oriented(spec)) {
      orientations = plinth::cli::simulate_orientations(spec, spec.options, threads);
      for (const auto& o : orientations) results.push_back(o.governing());
    } else {
      plinth::BatchOptions batch;
      batch.threads = threads;
      results = plinth::simulate_each(spec.body, spec.surface, spec.motions, spec.options, batch);
    }
  }
  py::dict out = to_python(plinth::cli::with_provenance(
      plinth::cli::simulation_summary_json(spec, results, orientations.empty() ? nullptr : &orientations)));
  if (!spec.options.histories.empty()) {
    if (spec.motion_list) {
      py::list motions = out["motions"];
      for (std::size_t i = 0; i < results.size(); ++i) motions[i]["history"] = history_dict(results[i].history);
    } else {
      out["history"] = history_dict(results.front().history);
    }
  }
  return out;
}

py::dict recommend(const py::dict& spec_dict, const std::string& base_dir, int threads) {
  const json j = spec_json(spec_dict);
  ordered_json result;
  {
    py::gil_scoped_release release;
    plinth::cli::RecommendSpec spec = plinth::cli::parse_recommend_spec(j, folder(base_dir));
    spec.options.threads = threads;
    const plinth::Recommendation r = plinth::recommend(spec.problem, spec.options);
    const auto run = plinth::cli::recommend_run_record("", ordered_json(j), folder(base_dir),
                                                       plinth::cli::hash_spec_inputs(j, folder(base_dir)),
                                                       spec.options.simulation.gravity_mps2);
    result = plinth::cli::recommend_result_json(spec, r, run);
  }
  return to_python(plinth::cli::with_provenance(std::move(result)));
}

py::dict calibrate(const py::dict& spec_dict, const std::string& base_dir) {
  const json j = spec_json(spec_dict);
  ordered_json result;
  {
    py::gil_scoped_release release;
    const plinth::cli::CalibrateSpec spec = plinth::cli::parse_calibrate_spec(j, folder(base_dir));
    result = plinth::cli::calibration_json(spec, plinth::calibrate(spec.problem, spec.options));
  }
  return to_python(plinth::cli::with_provenance(std::move(result)));
}

py::dict sweep(const py::dict& spec_dict, const std::string& base_dir, int threads) {
  const json j = spec_json(spec_dict);
  ordered_json result;
  {
    py::gil_scoped_release release;
    const plinth::cli::SweepSpec spec = plinth::cli::parse_sweep_spec(j, folder(base_dir));
    plinth::cli::SweepRunOptions options;
    options.threads = threads;
    options.progress = false;
    result = plinth::cli::sweep_json(plinth::cli::sweep_csv(plinth::cli::run_sweep(spec, options)));
  }
  return to_python(plinth::cli::with_provenance(std::move(result)));
}

}  // namespace

PYBIND11_MODULE(plinth, m) {
  m.doc() = "plinth: a rigid body (statue, vase, cabinet) on a shaking base; specs as dicts (docs/python.md)";
  m.attr("__version__") = PLINTH_VERSION;

  // Bad input: the CLI's message, starting with the JSON path of the culprit (exit code 2 there),
  // with the path alone as .path. A ValueError, so that generic handlers catch it.
  static py::exception<plinth::SpecError> spec_error(m, "SpecError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    const auto raise = [](const std::string& what, const std::string& path) {
      py::object instance = py::reinterpret_borrow<py::object>(spec_error.ptr())(what);
      instance.attr("path") = path;
      PyErr_SetObject(spec_error.ptr(), instance.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const plinth::SpecError& e) {
      raise(e.what(), e.path());
    } catch (const plinth::MotionReadError& e) {
      raise(e.what(), "");
    } catch (const std::invalid_argument& e) {
      raise(e.what(), "");  // validation below the spec layer, as the CLI's main treats it
    }
  });

  m.def("simulate", &simulate, py::arg("spec"), py::arg("base_dir") = ".", py::arg("threads") = 0,
        "Simulate a `plinth simulate` spec (a dict, docs/spec.md). Returns the CLI's JSON summary as a dict; with\n"
        "options.histories, each result also has \"history\": {column: numpy array}. Relative record paths resolve\n"
        "against base_dir. threads: over motions, 0 = all cores. Raises plinth.SpecError for bad input.");
  m.def("recommend", &recommend, py::arg("spec"), py::arg("base_dir") = ".", py::arg("threads") = 0,
        "Recommend the pad friction for a `plinth recommend` spec (docs/recommend.md); the CLI's JSON result.");
  m.def("calibrate", &calibrate, py::arg("spec"), py::arg("base_dir") = ".",
        "Fit mu_k, e, mu_s and a time shift to a `plinth calibrate` spec (docs/calibrate.md); the CLI's JSON result.");
  m.def("sweep", &sweep, py::arg("spec"), py::arg("base_dir") = ".", py::arg("threads") = 0,
        "Run a `plinth sweep` spec (docs/sweep.md); the CLI's JSON result (rows in the CSV's column order).");
  m.def("schema", [](const std::string& kind) { return to_python(plinth::cli::spec_schema(kind)); }, py::arg("kind") = "simulate",
        "The JSON Schema (draft 2020-12) of a spec kind: simulate, recommend, calibrate, sweep, fragility.");
}

"""The Python module (cli/python) against closed forms and against the plinth executable.

Run by ctest (tests/CMakeLists.txt) with PYTHONPATH at the built module, PLINTH_BINARY and
PLINTH_SOURCE_DIR set.
"""
import json
import os
import pathlib
import subprocess
import threading
import time

import numpy as np
import pytest

import plinth

BINARY = os.environ.get("PLINTH_BINARY", "plinth")
SOURCE = pathlib.Path(os.environ.get("PLINTH_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[3]))
EXAMPLES = SOURCE / "examples"
G = 9.80665  # standard gravity: the spec's "g" and the default options.gravity


def cli(command, spec_path):
    r = subprocess.run([BINARY, command, str(spec_path)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def without(result, *keys):
    return {k: v for k, v in result.items() if k not in keys}


def sliding_pulse_spec(accel, time_s):
    # A squat block (b/h = 2, far from rocking) on mu = 0.2 under a 0.5 g step of 0.5 s.
    return {
        "object": {"shape": "block", "width": 1.0, "height": 0.5, "mass": 10.0},
        "surface": {"mu_s": 0.2, "mu_k": 0.2},
        "motion": {"type": "inline", "time": time_s, "accel": accel, "units": "g"},
        "options": {"histories": ["x"], "history_dt": 1e-3},
    }


def test_version_and_kinds():
    assert plinth.__version__ == subprocess.run([BINARY, "--version"], capture_output=True, text=True).stdout.split()[1]
    assert plinth.schema("simulate")["$schema"] == "https://json-schema.org/draft/2020-12/schema"


def test_sliding_block_closed_form():
    """Rigid-plastic sliding block (Newmark 1965) under a rectangular pulse of A = 0.5 g for
    T = 0.5 s with Coulomb friction mu g: the block slips at A - mu g relative to the base
    while the pulse lasts, then decelerates at mu g, so the largest slide is
    (A - mu g) A T^2 / (2 mu g) = 0.09375 g m."""
    A, mu, T = 0.5 * G, 0.2, 0.5
    exact = (A - mu * G) * A * T * T / (2 * mu * G)
    # The step down takes 1e-9 s (piecewise-linear input): it adds ~v * 1e-9 m.
    time_s = np.array([0.0, T, T + 1e-9, 3.0])
    accel = np.array([0.5, 0.5, 0.0, 0.0])
    r = plinth.simulate(sliding_pulse_spec(accel, time_s))
    # Tolerance 1e-6 relative: the default rtol 1e-8 and event_tol 1e-10 s are far below it.
    assert r["max_abs_slide"] == pytest.approx(exact, rel=1e-6)
    assert r["time_in_mode"]["rock"] == 0
    x = r["history"]["x"]
    assert isinstance(x, np.ndarray) and x.dtype == np.float64
    # The history grid (1 ms) samples the parabola's top within (mu g / 2)(0.5 ms)^2 = 2.5e-7 m.
    assert np.max(np.abs(x)) == pytest.approx(exact, abs=1e-6)


def test_numpy_round_trip():
    """numpy in (samples, times, numpy scalars), numpy out; the same answer as plain lists."""
    time_s = np.linspace(0.0, 2.0, 401)
    accel = 0.4 * np.sin(2 * np.pi * 2.0 * time_s)
    spec = sliding_pulse_spec(accel, time_s)
    spec["surface"]["mu_s"] = np.float32(0.25)
    spec["object"]["mass"] = np.int64(10)
    from_numpy = plinth.simulate(spec)
    spec_lists = sliding_pulse_spec(accel.tolist(), time_s.tolist())
    spec_lists["surface"]["mu_s"] = float(np.float32(0.25))
    from_lists = plinth.simulate(spec_lists)
    hist = from_numpy.pop("history")
    assert without(from_numpy, "date") == without(from_lists, "history", "date")
    t = hist["t"]
    assert t.dtype == np.float64 and t.shape == hist["x"].shape
    assert t[0] == 0.0 and np.all(np.diff(t) > 0)
    # The history fed back as a motion: arrays of the module's own output are accepted as input.
    again = sliding_pulse_spec(hist["x"][:100] * 0.0, t[:100])
    assert plinth.simulate(again)["max_abs_slide"] == 0.0


def test_example_spec_gives_the_cli_answer():
    spec_path = EXAMPLES / "seed_rocking_bp1.json"
    spec = json.loads(spec_path.read_text())
    r = plinth.simulate(spec, base_dir=str(EXAMPLES))
    expected = cli("simulate", spec_path)
    r.pop("history", None)
    assert without(r, "date") == without(expected, "date")


def test_pair_example_gives_the_cli_answer():
    # Motion pairs and two footprint axes: the worst orientation and axis, as `plinth simulate`.
    spec_path = EXAMPLES / "simulate_site_pairs.json"
    r = plinth.simulate(json.loads(spec_path.read_text()), base_dir=str(EXAMPLES))
    expected = cli("simulate", spec_path)
    assert without(r, "date") == without(expected, "date")
    assert all(m["orientation"]["axis"] in ("width", "depth") for m in r["motions"])


def test_bad_input_has_the_cli_message():
    spec = sliding_pulse_spec([0.5, 0.5], [0.0, 1.0])
    spec["surface"]["mu_k"] = 0.3
    with pytest.raises(plinth.SpecError) as e:
        plinth.simulate(spec)
    assert str(e.value).startswith("surface.mu_k: 0.3 is larger than mu_s 0.2")
    assert e.value.path == "surface.mu_k"
    assert isinstance(e.value, ValueError)
    spec["surface"] = {"mu_s": 0.2, "mu_z": 1}
    with pytest.raises(plinth.SpecError, match=r"^surface\.mu_z: unknown key"):
        plinth.simulate(spec)
    with pytest.raises(plinth.SpecError, match=r"^motion\.accel\[1\]: must be a number"):
        plinth.simulate(sliding_pulse_spec([0.5, "x"], [0.0, 1.0]))
    with pytest.raises(plinth.SpecError, match=r"^object: has a value of Python type"):
        plinth.simulate({"object": object()})


def test_recommend_calibrate_sweep_give_the_cli_answers():
    for command, name in [("recommend", "recommend_default.json"), ("calibrate", "calibrate_seed_cp.json")]:
        spec_path = EXAMPLES / name
        r = getattr(plinth, command)(json.loads(spec_path.read_text()), base_dir=str(EXAMPLES))
        expected = cli(command, spec_path)
        assert without(r, "date", "wall_time", "conservation_record") == \
            without(expected, "date", "wall_time", "conservation_record"), command
        if command == "recommend":
            # The same record, but a dict has no spec file: only the record files it reads.
            mine, theirs = r["conservation_record"], expected["conservation_record"]
            assert mine["spec_file"] is None and mine["files"] == theirs["files"][1:]
            assert without(mine, "spec_file", "files", "date") == without(theirs, "spec_file", "files", "date")
    spec = json.loads((EXAMPLES / "sweep_mu_gamma.json").read_text())
    expected = cli("sweep", EXAMPLES / "sweep_mu_gamma.json")
    assert without(plinth.sweep(spec, base_dir=str(EXAMPLES)), "date") == without(expected, "date")


def test_the_gil_is_released_during_a_run():
    """A Python thread keeps running while plinth simulates in another one."""
    spec = {
        "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 10.0},
        "surface": {"mu_s": 0.7},
        "motions": [{"type": "kanai_tajimi", "pga": 0.4, "units": "g", "duration": 40, "seed": s} for s in range(400)],
    }
    span = {}

    def work():
        span["start"] = time.perf_counter()
        span["result"] = plinth.simulate(spec, threads=1)
        span["end"] = time.perf_counter()

    worker = threading.Thread(target=work)
    stamps = []
    worker.start()
    while worker.is_alive():
        stamps.append(time.perf_counter())  # pure Python: it runs only while this thread has the GIL
    worker.join()
    assert len(span["result"]["motions"]) == 400
    call = span["end"] - span["start"]
    inside = [span["start"]] + [t for t in stamps if span["start"] < t < span["end"]] + [span["end"]]
    largest_gap = max(b - a for a, b in zip(inside, inside[1:]))
    # With the GIL held through the call this loop would stop for all of it (one gap as long as
    # the call, less the microseconds of the Python-side conversions); released, it runs
    # throughout, paused only by the scheduler: a few ms, but up to about half the call on a
    # 2-core machine with builds beside the tests (0.5 of it was exceeded once). Hence 0.8 of the
    # call, which is 0.1-0.5 s here: still far below what holding the GIL gives.
    assert largest_gap < 0.8 * call, f"the loop stopped for {largest_gap:.3f} s of a {call:.3f} s call"

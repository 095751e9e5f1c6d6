"""`plinth schema KIND` against plinth's own parsers, checked with an independent validator
(python3-jsonschema, draft 2020-12):

- every examples/*.json validates against the schema of its kind;
- every bad input of the kinds a schema can express (an unknown key, a wrong type, a number
  outside its range, a string outside its accepted values), made by mutating each example at
  every place the schema constrains, fails the schema AND is refused by plinth with exit code 2
  and a message that starts with the JSON path of the culprit.

The mutations follow the schema, so every key, range and accepted string that the schema
states for an example is tried against the parser: a table entry the parser does not enforce,
or a parser rule the table lacks for an example's key, fails here.

Run by ctest (tests/CMakeLists.txt) with PLINTH_BINARY and PLINTH_SOURCE_DIR set; skipped when
jsonschema is not installed.
"""
import copy
import json
import math
import os
import pathlib
import subprocess
import tempfile

import pytest

jsonschema = pytest.importorskip("jsonschema", reason="PLINTH_SKIP: python3-jsonschema is not installed")

BINARY = os.environ.get("PLINTH_BINARY", "plinth")
SOURCE = pathlib.Path(os.environ.get("PLINTH_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = sorted((SOURCE / "examples").glob("*.json"))
KINDS = ["simulate", "recommend", "calibrate", "sweep", "fragility"]


def kind_of(spec):
    if "sweep" in spec:
        return "sweep"
    if "fragility" in spec:
        return "fragility"
    if "measured" in spec:
        return "calibrate"
    if "clearance" in spec:
        return "recommend"
    return "simulate"


_schemas = {}


def schema(kind):
    if kind not in _schemas:
        r = subprocess.run([BINARY, "schema", kind], capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        s = json.loads(r.stdout)
        jsonschema.Draft202012Validator.check_schema(s)
        _schemas[kind] = s
    return _schemas[kind]


def validator(kind):
    return jsonschema.Draft202012Validator(schema(kind))


def absolute_paths(node, base):
    """Record and measurement files relative to the example's folder, made absolute so that a
    mutated copy can live in a temporary folder."""
    if isinstance(node, dict):
        for k, v in node.items():
            if k == "path" and isinstance(v, str) and "shared/records/" in v and not (base / v).exists():
                # The shared records are read in place: a clone elsewhere has none, and the run
                # would stop at the missing file, not at the mutation.
                pytest.skip(f"{base / v} is missing (the records are not next to this clone)")
            if k == "path" and isinstance(v, str) and (base / v).exists():
                node[k] = str((base / v).resolve())
            else:
                absolute_paths(v, base)
    elif isinstance(node, list):
        for v in node:
            absolute_paths(v, base)


def load(example):
    spec = json.loads(example.read_text())
    absolute_paths(spec, example.parent)
    return spec


# --- walking an instance together with its schema ------------------------------------------

def resolve(root, s):
    while isinstance(s, dict) and "$ref" in s:
        s = root["$defs"][s["$ref"].split("/")[-1]]
    return s


def branch(root, s, instance):
    """The subschema that governs `instance`: through $ref, and the first anyOf/oneOf branch
    that accepts it (so "clearance": 0.1 follows the number branch, {...} the object one)."""
    s = resolve(root, s)
    for key in ("oneOf", "anyOf"):
        if key in s and "properties" not in s and "items" not in s:
            for b in s[key]:
                candidate = dict(b)
                candidate["$defs"] = root["$defs"]
                if jsonschema.Draft202012Validator(candidate).is_valid(instance):
                    return branch(root, b, instance)
            return None
    return s


def json_path(tokens):
    out = ""
    for t in tokens:
        if isinstance(t, int):
            out += f"[{t}]"
        else:
            out = t if not out else out + "." + t
    return out


def out_of_range(s):
    """Numbers just outside the schema's range."""
    values = []
    if "minimum" in s:
        m = s["minimum"]
        values.append(m - max(abs(m) * 1e-6, 1e-6))
    if "exclusiveMinimum" in s:
        values.append(s["exclusiveMinimum"])
    if "maximum" in s:
        m = s["maximum"]
        if math.isfinite(m) and abs(m) < 1e300:
            values.append(m + max(abs(m) * 1e-6, 1e-6))
    if "exclusiveMaximum" in s:
        values.append(s["exclusiveMaximum"])
    return values


def wrong_type(s):
    types = s.get("type")
    types = [types] if isinstance(types, str) else (types or [])
    if not types:
        return []
    if "string" not in types:
        return ["not a number" if ("number" in types or "integer" in types) else "text"]
    if "number" not in types and "integer" not in types and "boolean" not in types:
        return [12345]
    return []


def mutations(root, s, instance, tokens):
    """(description, tokens of the culprit, function that applies the mutation to a copy)."""
    s = branch(root, s, instance)
    if s is None:
        return
    if isinstance(instance, dict) and s.get("type") == "object":
        if s.get("additionalProperties") is False:
            yield ("unknown key", tokens + ["zz_unknown_key"], ("add", tokens, "zz_unknown_key", 1))
        props = s.get("properties", {})
        for k, v in instance.items():
            sub = props.get(k)
            if sub is None and isinstance(s.get("additionalProperties"), dict):
                sub = s["additionalProperties"]
            if sub is not None:
                yield from mutations(root, sub, v, tokens + [k])
        return
    if isinstance(instance, list) and "items" in s:
        for i, v in enumerate(instance[:3]):  # the first entries stand for the rest
            yield from mutations(root, s["items"], v, tokens + [i])
        return
    if isinstance(instance, bool):
        for w in wrong_type(s):
            yield ("wrong type", tokens, ("set", tokens, w))
        return
    if isinstance(instance, (int, float)):
        for x in out_of_range(s):
            yield (f"out of range ({x})", tokens, ("set", tokens, x))
        if s.get("type") == "integer":
            yield ("not whole", tokens, ("set", tokens, instance + 0.5))
        for w in wrong_type(s):
            yield ("wrong type", tokens, ("set", tokens, w))
        return
    if isinstance(instance, str):
        if "enum" in s:
            yield ("not an accepted value", tokens, ("set", tokens, "zz_not_a_value"))
        for w in wrong_type(s):
            yield ("wrong type", tokens, ("set", tokens, w))


def apply(spec, op):
    out = copy.deepcopy(spec)
    node = out
    tokens = op[1]
    for t in tokens[:-1] if op[0] == "set" else tokens:
        node = node[t]
    if op[0] == "add":
        node[op[2]] = op[3]
    else:
        node[tokens[-1]] = op[2]
    return out


def run_plinth(kind, spec):
    with tempfile.TemporaryDirectory() as d:
        path = pathlib.Path(d) / "spec.json"
        path.write_text(json.dumps(spec))
        args = [BINARY, kind, str(path)]
        if kind in ("sweep", "fragility"):
            args += ["--out-json", str(pathlib.Path(d) / "out.json")]
        return subprocess.run(args, capture_output=True, text=True, timeout=120)


# --- the tests ------------------------------------------------------------------------------

def test_examples_exist():
    assert len(EXAMPLES) >= 10


@pytest.mark.parametrize("kind", KINDS)
def test_schema_is_draft_2020_12(kind):
    s = schema(kind)
    assert s["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert s["additionalProperties"] is False


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_example_validates(example):
    spec = load(example)
    errors = list(validator(kind_of(spec)).iter_errors(spec))
    assert not errors, "\n".join(f"{json_path(list(e.absolute_path))}: {e.message}" for e in errors[:5])


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_schema_violations_are_refused_by_both(example):
    spec = load(example)
    kind = kind_of(spec)
    v = validator(kind)
    failures = []
    count = 0
    for what, culprit, op in mutations(schema(kind), schema(kind), spec, []):
        bad = apply(spec, op)
        count += 1
        where = json_path(culprit)
        if v.is_valid(bad):
            failures.append(f"{where} ({what}): the schema accepts it")
            continue
        r = run_plinth(kind, bad)
        if r.returncode != 2:
            failures.append(f"{where} ({what}): plinth exit {r.returncode}, {r.stderr.strip()[:200]}")
        elif not r.stderr.startswith("plinth: error: " + where):
            failures.append(f"{where} ({what}): plinth's message does not start with the path: {r.stderr.strip()[:200]}")
    assert count > 0
    assert not failures, f"{len(failures)} of {count} mutations:\n" + "\n".join(failures)


def test_spec_may_name_its_schema_and_version():
    spec = load(SOURCE / "examples" / "free_rocking.json")
    spec["$schema"] = "./simulate.schema.json"
    spec["plinth_version"] = "0.1"
    assert validator("simulate").is_valid(spec)
    r = run_plinth("simulate", spec)
    assert r.returncode == 0, r.stderr


def test_cross_key_rules_stay_with_the_parser():
    """What a schema cannot say (exactly one of two keys, mu_k <= mu_s) is the parser's: the
    schema accepts such a spec and plinth refuses it, never the reverse."""
    spec = load(SOURCE / "examples" / "free_rocking.json")
    spec["surface"]["mu_k"] = spec["surface"]["mu_s"] + 0.1
    assert validator("simulate").is_valid(spec)
    r = run_plinth("simulate", spec)
    assert r.returncode == 2 and r.stderr.startswith("plinth: error: surface.mu_k"), r.stderr

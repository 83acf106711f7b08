"""Parameter files (twst/io/params.py): the documented rules, one clear line
for every bad file, and a property-based test (Hypothesis) that any text,
any bytes and any value in an otherwise valid file give either a correct
result or exactly one line naming the file and key -- never a traceback,
never a partial output file."""
import csv
import datetime
import math
import os
import sys
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import twst
from helpers import GOOD_CORNER_FILE as GOOD, run_twst
from twst.io import params

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


@pytest.mark.parametrize("edit, message", [
    (("m1 = 150.0", "m1 = -150.0"), "key 'corner.m1': must be positive (kg), got -150.0"),
    (("m1 = 150.0", "m1 = \"heavy\""), "key 'corner.m1': must be a number in kg"),
    (("m1 = 150.0", "m1 = true"), "key 'corner.m1': must be a number in kg, got True"),
    (("c = 2000", "c = -1"), "key 'corner.c': must not be negative"),
    (("c = 2000", "c = 2000\nk9 = 1"), "unknown key 'corner.k9'"),
    (("k2 = 250000\n", ""), "missing key 'corner.k2' (rear tyre stiffness, N/m)"),
    (("title = \"t\"", "titel = \"t\""), "unknown key 'titel'"),
    (("title = \"t\"", "title = 3"), "key 'title': must be a string"),
    (("height = 0.12", "height = 0"), "key 'bump.height': must be positive"),
    (("height = 0.12", "height = 2.0"), "key 'bump.height': 2.0 is outside the physical range 0.001 to 1 m"),
    (("height = 0.12", "depth = 0.12"), "unknown key 'bump.depth'"),
    (("m1 = 150.0", "m1 = []"), "key 'corner.m1': empty list"),
    (("m1 = 150.0", "m1 = [150, nan]"), "key 'corner.m1[1]': must be finite"),
    (("m1 = 150.0", "m1 = { value = 150.0, sorce = \"x\" }"), "key 'corner.m1': unknown key 'sorce'"),
    (("m1 = 150.0", "m1 = { source = \"x\" }"), "key 'corner.m1': table needs a 'value'"),
    (("m1 = 150.0", "m1 = { value = 150.0, source = 1 }"), "key 'corner.m1.source': must be a string"),
    (("omega = [15.95]", "omega = [15.95, 0]"), "key 'excitation.omega[1]': must be positive"),
    (("omega = [15.95]", "omega = [15.95]\nspeed = 3"), "key 'excitation': only 'omega' (rad/s) is known"),
    (("[corner]", "[corner]\n[corner.sub]"), "unknown key 'corner.sub'"),
    (("[bump]", "[bump\n"), "not valid TOML"),
    (("m1 = 150.0", "m1 = 1" + "0" * 5000), "an integer too long to read"),
    (("m1 = 150.0", "m1 = " + "[" * 2000 + "]" * 2000), "nested too deeply"),
    (("m1 = 150.0\nm2 = 10.0\nk1 = 50000", "m1 = [" + ", ".join(["150.0"] * 1001) + "]\nm2 = [" +
      ", ".join(["10.0"] * 1000) + "]\nk1 = [50000, 60000]"),
     "table 'corner': its lists make 2,002,000 parameter combinations; at most 1,000,000"),
])
def test_bad_parameter_files_are_one_clear_line(tmp_path, edit, message):
    f = tmp_path / "p.toml"
    assert edit[0] in GOOD
    f.write_text(GOOD.replace(*edit))
    with pytest.raises(params.ParamError) as err:
        params.load(str(f))
    assert message in str(err.value) and str(err.value).startswith(f"{f}: ") and "\n" not in str(err.value)


def test_unreadable_inputs(tmp_path):
    (tmp_path / "latin1.toml").write_bytes(GOOD.replace("t", "\xe9", 1).encode("latin-1"))
    with pytest.raises(params.ParamError, match="not UTF-8 text"):
        params.load(str(tmp_path / "latin1.toml"))
    with pytest.raises(params.ParamError, match="not a regular file"):
        params.load(str(tmp_path))
    with pytest.raises(params.ParamError, match=r"no such file or preset \(presets: paper, rickshaw\)"):
        params.load(str(tmp_path / "none.toml"))
    with pytest.raises(params.ParamError, match=r"needs a \[vehicle\] \(twst6, 6-DOF\) or \[corner\] \(twst2, 2-DOF\) "
                                                r"table"):
        (tmp_path / "empty.toml").write_text('title = "nothing"\n')
        params.load(str(tmp_path / "empty.toml"))


def test_good_file_and_presets_load(tmp_path):
    f = tmp_path / "p.toml"
    f.write_text(GOOD)
    ps = params.load(str(f))
    assert ps.values("corner") == {"m1": [150.0], "m2": [10.0], "k1": [50000.0], "k2": [250000.0], "c": [2000.0]}
    assert ps.bump == {"height": 0.12, "length": 4.8} and ps.omega == [15.95] and ps.title == "t"
    assert set(params.preset_names()) >= {"paper", "rickshaw"}
    rick = params.load("rickshaw")
    assert all(rick.sources["vehicle", n] for n in twst.TWST6.parameter_names)  # every value has its source



BOTH_TABLES = [n for n in params.preset_names() if {"vehicle", "corner"} <= set(params.load(n).models)]


def test_a_preset_describes_one_vehicle_in_both_models():
    assert "rickshaw" in BOTH_TABLES


@pytest.mark.parametrize("name", BOTH_TABLES)
def test_a_presets_corner_is_its_vehicles_rear_corner(name):
    """A preset with both tables describes one vehicle: its [corner] is the
    [vehicle]'s rear corner by the paper's renaming, written here from its
    meaning (the body's static share over one rear strut, the rear spring,
    the tyre, the rear damper) to the values' printed precision."""
    ps = params.load(name)
    v = {k: vals[0] for k, vals in ps.values("vehicle").items()}
    c = {k: vals[0] for k, vals in ps.values("corner").items()}
    share = v["m1"] * v["L1"] / (v["L1"] + v["L2"]) / 2   # the rear axle's share, over one of two struts
    assert c["m1"] == pytest.approx(share, abs=0.05)
    assert (c["m2"], c["k1"], c["k2"], c["c"]) == (v["m2"], v["k2"], v["k3"], v["c2"])

# ------------------------------------------------------------------ property-based

INFO = twst.core.description.model_info()
SPECS = {f"corner.{p['name']}": p for p in INFO["models"]["twst2"]["parameters"]}
SPECS.update({f"bump.{q['name']}": dict(q, sign="positive") for q in INFO["bump"]})
SPECS["excitation.omega"] = dict(INFO["frequency"], sign="positive")


def _number_ok(v, spec) -> bool:
    """The documented rule for one number, written here."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return False
    try:
        x = float(v)
    except OverflowError:
        return False
    if not math.isfinite(x):
        return False
    if spec["sign"] == "positive" and not x > 0 or spec["sign"] == "nonnegative" and x < 0:
        return False
    return spec["lower"] <= x <= spec["upper"]


def expected(key, value):
    """What loading GOOD with ``key`` set to ``value`` must give: the loaded
    value (as the loader reports it) if the file is valid, else None."""
    if key == "title":
        return value if isinstance(value, str) else None
    if key == "labels.k1":  # k1 has one value in GOOD
        ok = isinstance(value, list) and len(value) == 1 and all(
            isinstance(x, (str, int, float)) and not isinstance(x, bool) for x in value)
        return value if ok else None
    spec = SPECS[key]
    if key.startswith("bump."):
        return float(value) if _number_ok(value, spec) else None
    if (key.startswith("corner.") or key == "excitation.omega") and isinstance(value, dict):
        if set(value) - {"value", "source"} or "value" not in value or not isinstance(value.get("source", ""), str):
            return None
        value = value["value"]
    items = value if isinstance(value, list) else [value]
    if not items or not all(_number_ok(x, spec) for x in items):
        return None
    return [float(x) for x in items]


def loaded(ps, key):
    table, _, name = key.partition(".")
    if key == "title":
        return ps.title
    if table == "labels":
        return ps.labels[name]
    if table == "bump":
        return ps.bump[name]
    if table == "excitation":
        return ps.omega
    return ps.models[table][name]


def _toml_string(text: str) -> str:
    """A TOML basic string: quote, backslash and control characters escaped."""
    out = []
    for ch in text:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def toml_value(v) -> str:
    """A TOML value, written here for the types the strategy draws."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return "nan" if v != v else "inf" if v == math.inf else "-inf" if v == -math.inf else repr(v)
    if isinstance(v, str):
        return _toml_string(v)
    if isinstance(v, datetime.datetime):
        return v.isoformat()
    if isinstance(v, list):
        return "[" + ", ".join(map(toml_value, v)) + "]"
    return "{ " + ", ".join(f"{_toml_string(k)} = {toml_value(x)}" for k, x in v.items()) + " }"


def with_value(key, value) -> str:
    """GOOD with one key (TABLE.NAME, or a top-level NAME) set to value."""
    table, name = key.split(".") if "." in key else ("", key)
    lines, current, done = [], "", False
    for line in GOOD.splitlines():
        if line.startswith("["):
            if current == table and not done:
                lines.append(f"{name} = {toml_value(value)}")
                done = True
            current = line.strip("[]")
        if "=" in line and (current + "." if current else "") + line.split("=")[0].strip() == key:
            line, done = f"{name} = {toml_value(value)}", True
        lines.append(line)
    if not done:
        lines += ([f"[{table}]"] if table != current else []) + [f"{name} = {toml_value(value)}"]
    return "\n".join(lines) + "\n"


scalars = st.one_of(
    st.integers(min_value=-2 ** 63, max_value=2 ** 63 - 1), st.integers(min_value=10 ** 300, max_value=10 ** 320),
    st.floats(allow_nan=True, allow_infinity=True), st.floats(min_value=1e-3, max_value=1e5),
    st.sampled_from([0, 0.0, -0.0, 5e-324, 1e308, 1e-308, 0.12, 4.8, 150, 2000, 1e5, 1e5 + 1e-9]),
    st.booleans(), st.text(alphabet=st.characters(blacklist_categories=("Cs",)), max_size=8),
    st.datetimes(min_value=datetime.datetime(1900, 1, 1), max_value=datetime.datetime(2100, 1, 1)),
)
values = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4),
    st.dictionaries(st.sampled_from(["value", "source", "x"]), inner, max_size=3)), max_leaves=6)
keys = st.sampled_from(sorted(SPECS) + ["title", "labels.k1"])


def _check_error(message, path, key=None):
    assert message.startswith(f"{path}: ") and "\n" not in message, message
    if key is not None:
        assert f"'{key}" in message, (key, message)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(key=keys, value=values)
def test_any_value_in_a_valid_file_is_loaded_exactly_or_named(key, value):
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "p.toml"
        path.write_text(with_value(key, value), encoding="utf-8")
        want = expected(key, value)
        try:
            ps = params.load(str(path))
        except params.ParamError as exc:
            assert want is None, (key, value, str(exc))
            _check_error(str(exc), path, None if key == "title" else key)
            return
        assert want is not None, (key, value)
        got = loaded(ps, key)
        assert got == want and type(got) is type(want), (key, value, got)


def _load_any(data: bytes):
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "p.toml"
        path.write_bytes(data)
        try:
            ps = params.load(str(path))
        except params.ParamError as exc:
            _check_error(str(exc), path)
            return
    # loaded: it must be what the TOML says
    doc = tomllib.loads(data.decode("utf-8"))
    for table, model in params.MODEL_TABLES.items():
        if table in doc:
            for name in twst.MODELS[model].parameter_names:
                raw = doc[table][name]
                raw = raw["value"] if isinstance(raw, dict) else raw
                assert ps.models[table][name] == [float(x) for x in (raw if isinstance(raw, list) else [raw])]


@settings(max_examples=200, deadline=None)
@given(text=st.text(alphabet=st.characters(blacklist_categories=("Cs",))))
def test_any_text_is_a_result_or_one_line(text):
    _load_any(text.encode("utf-8"))


@settings(max_examples=200, deadline=None)
@given(data=st.binary())
def test_any_bytes_are_a_result_or_one_line(data):
    _load_any(data)


@settings(max_examples=100, deadline=None)
@given(head=st.sampled_from(["", "[corner]\n", GOOD]),
       text=st.text(alphabet="[]{}=\"'.,#\n 0123456789aeinf-+_mkc", max_size=60))
def test_toml_like_noise_is_a_result_or_one_line(head, text):
    _load_any((head + text).encode("utf-8"))


@settings(max_examples=5, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(key=keys, value=values)
def test_the_command_on_any_value_is_a_result_or_one_line_and_no_file(key, value):
    """A handful of the same files through `twst sweep` in a fresh process."""
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "p.toml").write_text(with_value(key, value), encoding="utf-8")
        r = run_twst("sweep", "--params", "p.toml", "--csv", "out.csv", cwd=tmp, timeout=120, env=dict(os.environ))
        assert "Traceback" not in r.stderr, r.stderr
        if r.returncode == 0:
            assert expected(key, value) is not None, (key, value)
            with open(Path(tmp) / "out.csv", newline="") as f:
                for row in csv.DictReader(f):
                    assert all(math.isfinite(float(v)) for k, v in row.items() if k not in ("k1_label", "occupants"))
        else:
            assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
            assert sorted(os.listdir(tmp)) == ["p.toml"]
            if expected(key, value) is not None:
                assert "not finite" in r.stderr, r.stderr

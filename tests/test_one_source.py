"""Guards of the first rule: the model is described once, as data; twst/ does
numerics on generated code and never re-types an equation or a constant of
the model.  These read the sources (AST), beside the numerical tests that
check the generated code itself."""
import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUNTIME = sorted((ROOT / "twst").rglob("*.py"))
DERIVE = sorted((ROOT / "derive").rglob("*.py"))


def _trees(paths):
    for path in paths:
        yield path.relative_to(ROOT), ast.parse(path.read_text(encoding="utf-8"), str(path))


def test_no_runtime_module_types_gravity():
    """Gravity lives in the model data (derive/model/gravity.py) and reaches
    the runtime only through generated code (the ``static`` kernels, the
    nonlinear models): no constant near 9.8 m/s^2, no STANDARD_GRAVITY."""
    found = []
    for rel, tree in _trees(RUNTIME):
        for node in ast.walk(tree):
            if isinstance(node, ast.Constant) and isinstance(node.value, float) and abs(node.value - 9.8) < 0.05:
                found.append(f"{rel}:{node.lineno}: {node.value!r}")
            name = node.id if isinstance(node, ast.Name) else node.attr if isinstance(node, ast.Attribute) else ""
            if "GRAVITY" in name.upper() and name != "gravity":
                found.append(f"{rel}:{node.lineno}: {name}")
    assert not found, found
    assert not (ROOT / "twst" / "core" / "statics.py").exists()


def test_gravity_is_written_once_in_the_model_data():
    """One value of g in derive/ (derive/model/gravity.py), used by every model."""
    from derive.model import MODELS, NONLINEAR, gravity
    holders = []
    for rel, tree in _trees(DERIVE):
        for node in ast.walk(tree):
            if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and node.value in (
                    980665, 9.80665, 98066.5):
                holders.append(str(rel))
    assert holders == ["derive/model/gravity.py"], holders
    for m in list(MODELS.values()) + list(NONLINEAR.values()):
        assert m.gravity is gravity.g and m.gravity_value is gravity.STANDARD_GRAVITY, m.name


def _names_and_families():
    """Every output and coordinate name of every model, and the output name
    families (a name less its element: ``tyre_``, ``defl_``, ``lift_accel_``)."""
    from twst.core import description
    infos = [description.model(n) for n in description.model_names()]
    infos += [description.nonlinear_model(n) for n in description.nonlinear_model_names()]
    names, families = set(), set()
    for info in infos:
        names |= {c["name"] for c in info["coordinates"]}
        for o in info["outputs"]:
            names.add(o["name"])
            if o["element"] and o["name"].endswith("_" + o["element"]) and o["kind"] != "coordinate":
                families.add(o["name"][: -len(o["element"])])
    return names, families


def _spelled(node, names, families) -> bool:
    """Is this expression an output or coordinate name typed or built from its spelling?"""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value in names or node.value in families
    if isinstance(node, ast.JoinedStr) and node.values:
        first = node.values[0]
        return isinstance(first, ast.Constant) and first.value in families
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
        return _spelled(node.left, names, families)
    return False


def test_no_runtime_module_finds_an_output_by_its_spelling():
    """Outputs are found by kind and element, coordinates by role (model data:
    generated/model_info.json), never by a name, a name prefix or a unit:
    no out.index("x1"), startswith("tyre_"), c.output(f"lift_accel_{...}"),
    f"defl_{strut}", coord.get("theta"), coordinate["unit"] == "m"."""
    names, families = _names_and_families()
    assert {"tyre_", "defl_", "tyre_force_", "lift_accel_"} <= families
    found = []
    for rel, tree in _trees(RUNTIME):
        for node in ast.walk(tree):
            where = f"{rel}:{getattr(node, 'lineno', '?')}"
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
                if node.func.attr in ("startswith", "endswith") and any(
                        isinstance(a, ast.Constant) and (a.value in families or a.value in names) for a in node.args):
                    found.append(f"{where}: {node.func.attr}({ast.unparse(node.args[0])})")
                if node.func.attr in ("index", "output", "get") and any(_spelled(a, names, families)
                                                                         for a in node.args):
                    found.append(f"{where}: {ast.unparse(node)}")
            if isinstance(node, ast.JoinedStr) and len(node.values) == 2 and _spelled(node, names, families):
                found.append(f"{where}: {ast.unparse(node)}")
            if isinstance(node, ast.Compare) and isinstance(node.left, ast.Subscript):
                key = node.left.slice
                if isinstance(key, ast.Constant) and key.value == "unit" and any(
                        isinstance(c, ast.Constant) and c.value == "m" for c in node.comparators):
                    found.append(f"{where}: {ast.unparse(node)}")
    assert not found, "\n".join(found)


def test_parameter_tables_come_from_the_model_data():
    """Which table of a parameter file holds which model's parameters is model
    data (Model.parameter_table, written to model_info.json), read by the
    parameter loader; the loader names no model."""
    from derive.model import MODELS, NONLINEAR
    from twst.core import description
    from twst.io import params
    assert params.MODEL_TABLES == {m.parameter_table: n for n, m in MODELS.items()} == {
        description.model(n)["parameter_table"]: n for n in description.model_names()}
    assert params.NONLINEAR_TABLES == {m.parameter_table: n for n, m in NONLINEAR.items()}
    for n, m in NONLINEAR.items():
        assert m.parameter_table == m.base.parameter_table and params.table_of(n) == params.table_of(m.base.name)
    models = set(MODELS) | set(NONLINEAR)
    (rel, tree), = _trees([ROOT / "twst" / "io" / "params.py"])
    named = [f"{rel}:{n.lineno}: {n.value}" for n in ast.walk(tree)
             if isinstance(n, ast.Constant) and isinstance(n.value, str) and n.value in models]
    assert not named, named


def test_the_road_profile_is_not_retyped_in_the_runtime():
    """The bump's profile is printed into C from derive/model/road.py and
    reaches Python through twst_bump_heights; twst/road computes no cosine."""
    found = [f"{rel}:{n.lineno}" for rel, tree in _trees(sorted((ROOT / "twst" / "road").glob("*.py")))
             for n in ast.walk(tree) if isinstance(n, ast.Attribute) and n.attr == "cos"]
    assert not found, found


def test_the_inverse_renaming_is_derived_and_read_from_the_model_data(monkeypatch):
    """model_info.json's inverse of the 2-DOF renaming, composed with the
    renaming itself (derive/model/twst2.py), is the identity, exactly; the
    stability study's body mass is that inverse, read at run time."""
    import sympy as sp
    from derive.model import twst2, twst6
    from twst.core import description, expression
    from twst.paper import stability
    prefix, inverse = description.inverse_renaming_2dof()
    six = {p.symbol.name: p.symbol for p in twst6.PARAMETERS}
    forward = {prefix + n: sp.sympify(e, locals=six) for n, e, _ in twst2.RENAMING
               if n in {p.symbol.name for p in twst2.PARAMETERS}}
    assert set(inverse) == {"m1", "m2", "k2", "k3", "c2"}
    for name, text in inverse.items():
        back = sp.sympify(text, locals={**six, **{k: sp.Symbol(k) for k in forward}}).subs(
            {sp.Symbol(k): v for k, v in forward.items()})
        assert sp.simplify(back - six[name]) == 0, name
    v = {"L1": 1.33, "L2": 0.67}
    assert stability.body_mass(114.7, v) == expression.evaluate(inverse["m1"], {**v, prefix + "m1": 114.7})
    info = dict(description.model_info(), renaming_2dof_inverse={"prefix": prefix, "parameters": [
        ["m1", f"3*{prefix}m1"]]})
    monkeypatch.setattr(description, "model_info", lambda: info)
    assert stability.body_mass(114.7, v) == 3 * 114.7


def test_expressions_from_the_model_data_are_arithmetic_only():
    import numpy as np
    import pytest
    from twst.core import expression
    assert expression.evaluate("2*a*(b + c)/b - -1", {"a": 1.5, "b": 2.0, "c": 1.0}) == 2 * 1.5 * 3 / 2 + 1
    assert np.allclose(expression.evaluate("a**2", {"a": np.array([1.0, 2.0])}), [1, 4])
    for bad in ("__import__('os')", "a.real", "[a]", "a if a else 1", "True"):
        with pytest.raises(ValueError, match="not arithmetic"):
            expression.evaluate(bad, {"a": 1.0})
    with pytest.raises(KeyError, match="no value for z"):
        expression.evaluate("z", {})

"""Outputs by kind and element, coordinates by role: what the model data says
of them (generated/model_info.json), and that the runtime's figures do not
change when every output and coordinate is renamed -- they are found by
what they are, never by how they are spelled."""
import copy

import numpy as np
import pytest

import twst
from helpers import random_twst6
from reference_vehicle import RICKSHAW
from twst.analysis import crossing as crossing_mod
from twst.analysis import design, ride
from twst.core import description, nonlinear
from twst.core import modes as modes_mod
from twst.core.compiled import CompiledModel
from twst.road import iso8608
from twst.road.wheels import bump_under


def _infos():
    yield from ((n, description.model(n)) for n in description.model_names())
    yield from ((n, description.nonlinear_model(n)) for n in description.nonlinear_model_names())


@pytest.mark.parametrize("name, info", list(_infos()), ids=lambda x: x if isinstance(x, str) else "")
def test_every_output_belongs_to_an_element_of_the_model(name, info):
    """Each coordinate has a role and the body or wheel it moves; each strut
    has one deflection output, each tyre one force output (dynamic for the
    linear models, total for the nonlinear ones), each coordinate one output."""
    roles = {(c["role"], c["element"]) for c in info["coordinates"]}
    wheels = {w["name"]: w["coordinate"] for w in info["wheels"]}
    assert {("wheel_hop", w) for w in wheels} <= roles and len(roles) == len(info["coordinates"])
    for c in info["coordinates"]:
        if c["role"] == "wheel_hop":
            assert wheels[c["element"]] == c["name"]
    heave = [c for c in info["coordinates"] if c["role"] == "heave"]
    assert len(heave) == 1 and heave[0]["unit"] == "m"
    rotations = [c for c in info["coordinates"] if c["role"] in ("roll", "pitch", "yaw")]
    assert all(c["unit"] == "rad" for c in rotations)
    kinds = {}
    for o in info["outputs"]:
        kinds.setdefault(o["kind"], []).append(o["element"])
    assert kinds["coordinate"] == [c["name"] for c in info["coordinates"]]
    assert kinds["deflection"] == [s["name"] for s in info["struts"]]
    force = "tyre_force" if "linear" in info else "dynamic_tyre_force"
    assert kinds[force] == [t["name"] for t in info["tyres"]]
    if "linear" in info:
        assert "dynamic_tyre_force" not in kinds
        assert kinds["compression"] == kinds["contact"] == [t["name"] for t in info["tyres"]]
        assert sorted(kinds.get("lift_accel", [])) == sorted(kinds.get("tip_roll", [])) == sorted(
            ax["lifts"] for ax in info["tip_axes"])


def test_the_roles_are_those_of_the_paper():
    six = twst.TWST6
    assert [six.coordinate_names[six.find_coordinate(r)] for r in ("heave", "roll", "pitch")] == ["x1", "theta",
                                                                                                   "alpha"]
    assert six.coordinate_names[six.find_coordinate("wheel_hop", "rear_left")] == "x3"
    assert twst.TWST2.find_coordinate("roll") is None and twst.TWST2.coordinate_output("roll") is None
    assert twst.TWST6NL.output_names[twst.TWST6NL.coordinate_output("roll")] == "roll"
    assert twst.TWST2.output_names[twst.TWST2.output_index("dynamic_tyre_force")] == "tyre_rear"
    with pytest.raises(KeyError, match="of kind 'tyre_force'"):
        twst.TWST2.output_index("tyre_force")
    with pytest.raises(KeyError, match="name the body or wheel"):
        twst.TWST6.find_coordinate("wheel_hop")


# ------------------------------------------------------------------ the same figures under other names
def renamed(info: dict) -> dict:
    """The same model with every coordinate and output renamed."""
    info = copy.deepcopy(info)
    cmap = {c["name"]: f"q{i}" for i, c in enumerate(info["coordinates"])}
    omap = {o["name"]: f"out{i}" for i, o in enumerate(info["outputs"])}
    for c in info["coordinates"]:
        c["name"] = cmap[c["name"]]
        if "output" in c:
            c["output"] = omap[c["output"]]
    for w in info["wheels"]:
        w["coordinate"] = cmap[w["coordinate"]]
    for o in info["outputs"]:
        o["name"] = omap[o["name"]]
        if o["kind"] == "coordinate":
            o["element"] = cmap[o["element"]]
    if "frf_outputs" in info:
        info["frf_outputs"] = [omap[n] for n in info["frf_outputs"]]
    return info


def test_ride_design_and_mode_pictures_do_not_depend_on_output_names(rng, tmp_path):
    model = twst.TWST6
    other = CompiledModel(model.name, renamed(model.info))
    assert not set(other.output_names) & set(model.output_names)
    p = random_twst6(rng, 2)
    road = iso8608.road_class("C")
    a, b = ride.ride(model, p, road, [30.0, 50.0]), ride.ride(other, p, road, [30.0, 50.0])
    for key in ("a_w", "body_accel_rms", "tyre_force_rms", "static_load", "travel_rms"):
        np.testing.assert_array_equal(getattr(a, key), getattr(b, key), err_msg=key)
    problems = [design.Problem(m, p, ["k1", "c2"], [2e4, 500.0], [8e4, 3000.0], road, [40.0], 0.1, 0.05)
                for m in (model, other)]
    for pr in problems:
        pr.fit_grid([pr.start])
    fa, fb = (pr.figures(pr.start * 1.1, grad=True) for pr in problems)
    np.testing.assert_array_equal(problems[0].y(fa), problems[1].y(fb))
    np.testing.assert_array_equal(problems[0].dy(fa), problems[1].dy(fb))
    assert [g[:3] for g in modes_mod.strut_geometry(model, p[0])] == [g[:3] for g in
                                                                      modes_mod.strut_geometry(other, p[0])]


def test_crossing_figures_do_not_depend_on_output_names(monkeypatch):
    model = twst.TWST6NL
    info = renamed(model.info)
    monkeypatch.setattr(description, "nonlinear_model", lambda name: info)
    other = nonlinear.NonlinearModel(model.name)
    assert not set(other.output_names) & set(model.output_names)
    figs = []
    for m in (model, other):
        road = bump_under(m, RICKSHAW, "rear_left", 0.12, 4.8, 30 / 3.6)
        figs.append(crossing_mod.figures(crossing_mod.crossing(m, RICKSHAW, road, duration=1.0)).as_json())
    assert figs[0] == figs[1] and figs[0]["peak_roll_deg"] > 0 and figs[0]["airborne_s"]["rear_left"] > 0

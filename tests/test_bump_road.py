"""The road under the wheels comes from the generated C (twst_bump_heights,
printed from derive/model/road.py), the same profile the integrator sees:
against eq. (10) written here and SymPy's evaluation of the model data, at
the contact changes of a crossing, and its error codes."""
import math

import numpy as np
import pytest
import sympy as sp

import twst
from reference_vehicle import RICKSHAW
from twst.road.wheels import BumpUnderWheels, bump_under

from derive.model import road as road_data


def cosine_bump(t, start, height, length, speed):
    """Eq. (10) in time: H/2 (1 - cos(2 pi v (t - t0) / L)) while the tyre is on the bump, else 0."""
    s = speed * (np.asarray(t, dtype=float) - start)
    return np.where((s >= 0) & (s <= length), height / 2 * (1 - np.cos(2 * math.pi * s / length)), 0.0)


def test_generated_heights_are_eq_10_and_the_model_data():
    b = BumpUnderWheels(0.12, 4.8, 10.0, (True, False, True), (0.0, 0.0, 0.25), "test")
    t = np.concatenate([[-1.0, 0.0, 0.24, 0.48, 0.49, 0.73, 2.0], np.linspace(-0.1, 1.0, 45)])
    y = b.heights(t)
    assert y.shape == (t.size, 3) and np.all(y[:, 1] == 0.0)
    for j, (under, start) in enumerate(zip(b.under, b.start)):
        if under:
            np.testing.assert_allclose(y[:, j], cosine_bump(t, start, 0.12, 4.8, 10.0), rtol=1e-14, atol=1e-16)
    np.testing.assert_allclose(y[[2, 4], [0, 2]], [0.12, 0.12], rtol=1e-15)  # the crest, half a length in
    assert y[5, 2] == y[3, 0] == 0.0  # the end of each tyre's bump
    profile = sp.lambdify(road_data.t, road_data.PROFILE_OF_TIME.subs({road_data.H: 0.12, road_data.L: 4.8,
                                                                       road_data.v: 10.0}))
    inside = (t > 0) & (t < 0.48)
    np.testing.assert_allclose(y[inside, 0], [profile(x) for x in t[inside]], rtol=1e-13, atol=1e-16)
    assert b.heights(0.24).shape == (3,) and b.heights(np.zeros((2, 0))).shape == (2, 0, 3)


def test_the_heights_are_those_the_integrator_sees():
    """At every located contact change of a crossing, the fired tyre's
    compression from the state and these heights is zero."""
    model = twst.TWST6NL
    road = bump_under(model, RICKSHAW, "rear_left", 0.12, 4.8, 30 / 3.6)
    sim = model.simulate(RICKSHAW, np.linspace(0, 1.5, 4), road)
    assert len(sim.events) >= 2
    times = np.array([e[0] for e in sim.events])
    at = model.simulate(RICKSHAW, np.concatenate([[0.0], times]), road)
    g = model.compression(RICKSHAW, at.x[1:], road.heights(times))
    for k, (_, tyre, _) in enumerate(sim.events):
        assert abs(g[k, model.tyre_names.index(tyre)]) < 1e-9


def test_bad_bumps_and_times_are_refused_and_nothing_is_written():
    with pytest.raises(twst.TwstError, match="NaN or infinite"):
        BumpUnderWheels(0.12, 4.8, 10.0, (True,), (0.0,)).heights([0.0, np.nan])
    with pytest.raises(twst.TwstError, match="outside its physical range"):
        BumpUnderWheels(5.0, 4.8, 10.0, (True,), (0.0,)).heights([0.0])
    from twst._twst_c import ffi, lib
    bump = ffi.new("twst_bump *", {"height": 0.12, "length": 4.8, "speed": 10.0, "n": 2})
    t, y = np.array([0.1, np.inf]), np.full((2, 2), 7.0)
    buf = lambda a: ffi.from_buffer("double[]", a)  # noqa: E731
    assert lib.twst_bump_heights(bump, 2, buf(t), buf(y)) == lib.TWST_ERR_NONFINITE and np.all(y == 7.0)
    assert lib.twst_bump_heights(ffi.NULL, 0, ffi.NULL, ffi.NULL) == lib.TWST_ERR_NULL
    assert lib.twst_bump_heights(bump, 0, ffi.NULL, ffi.NULL) == lib.TWST_OK
    bump.speed = -1.0
    assert lib.twst_bump_heights(bump, 2, buf(t), buf(y)) == lib.TWST_ERR_NONPOSITIVE and np.all(y == 7.0)

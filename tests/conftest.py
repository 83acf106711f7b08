"""Shared fixtures.  The installed runtime ``twst`` comes from site-packages;
the build-time ``derive`` package from this checkout (appended to sys.path
last, so that the repo's uncompiled twst/ never shadows the installed one)."""
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.append(str(ROOT))

PAPER = ROOT.parent / "shared" / "paper" / "twst-vibration-paper.md"


def random_twst6(rng, n=1):
    """Physically plausible 6-DOF parameter sets (12 values, TWST6 order)."""
    lo = np.array([120, 6, 20, 60, 15e3, 20e3, 120e3, 500, 500, 0.6, 0.3, 0.4])
    hi = np.array([320, 14, 90, 260, 60e3, 90e3, 320e3, 3000, 3000, 1.6, 0.9, 0.65])
    return lo + (hi - lo) * rng.random((n, 12))


def random_twst2(rng, n=1):
    lo = np.array([100, 6, 30e3, 150e3, 500])
    hi = np.array([260, 14, 90e3, 350e3, 4000])
    return lo + (hi - lo) * rng.random((n, 5))


@pytest.fixture
def rng():
    return np.random.default_rng(20261212)

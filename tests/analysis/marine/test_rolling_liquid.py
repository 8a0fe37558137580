"""The rolling error of an instrument with a liquid ballistic: the liquid's imbalance is
a state of the periodic motion (five rows, not four), and the motion found is periodic
under the equations that carry it."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from gyrocompass.analysis.marine.rolling import RollingMotion, rolling_error, rolling_scenario
from gyrocompass.equations import System
from gyrocompass.io import load_scenario
from gyrocompass.model import Damping

SMALL = Path(__file__).resolve().parents[3] / "examples" / "certify-small.toml"


def _liquid() -> object:
    sc = load_scenario(SMALL)
    damping = replace(sc.instrument.damping, ballistic=1e-4, ballistic_lag=10.0)
    assert isinstance(damping, Damping) and damping.has_ballistic
    return replace(sc, instrument=replace(sc.instrument, damping=damping))


def test_the_periodic_motion_carries_the_liquid_and_is_periodic() -> None:
    sc = _liquid()
    motion = RollingMotion(6.0, math.radians(5.0), 0.0, 0.0, 0.0)
    course = math.radians(45.0)
    res = rolling_error(sc, motion, course)  # type: ignore[arg-type]
    assert res.states.shape == (5, 32)
    # Oracle: the exact equations, liquid included, integrated over one roll period
    # from the first sample by DOP853 at rtol 1e-12, return to it.  The harmonic
    # balance is spectral in 32 samples of a motion smooth in time: measured 6e-16 on
    # every state; 1e-12 leaves room for the integrator's rounding on other machines,
    # far below the swings (1e-3 rad in alpha, 3e-6 in the liquid's imbalance).
    rolling = rolling_scenario(sc, motion, course)  # type: ignore[arg-type]
    system = System.of(rolling)
    assert system.liquid == 1
    p = system.parameters(rolling)
    y0 = res.states[:, 0]
    sol = solve_ivp(
        lambda t, y: system.rhs(math, t, list(y), p),
        (0.0, motion.period),
        y0,
        method="DOP853",
        rtol=1e-12,
        atol=1e-14,
    )
    assert sol.success
    np.testing.assert_allclose(sol.y[:, -1], y0, rtol=0.0, atol=1e-12)
    # The liquid follows the apparent gravity's tilt with its 10 s lag: its imbalance
    # swings by 3.14e-6 peak to peak over the 6 s roll (measured; the 1 % covers the
    # harmonic balance's convergence tolerance).
    assert float(np.ptp(res.states[4])) == pytest.approx(3.14e-6, rel=0.01)
    # Physical value: a ballistic of 1e-4 N m/rad on the small instrument hardly moves
    # the intercardinal rolling error from the classical formula's 31.75 deg at 45 deg
    # (the formula ignores the ballistic; measured 31.758 deg, 1.5e-4 relative).
    assert math.degrees(res.error) == pytest.approx(math.degrees(res.classical_error), rel=1e-3)
    assert math.degrees(res.error) == pytest.approx(31.758, abs=0.01)

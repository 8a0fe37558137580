"""heyoka's Taylor method, DOP853 and Radau agree to within their tolerances.

Each is compared with heyoka at 1e-15.  Error scales: heyoka holds each step's error
below ``tol * max(1, |y|_inf)`` (absolute for the 4-state steady system, whose states
are < 1; for the 7-state voyage system the largest state is the latitude or the
course in rad, the speed being integrated as v/R); SciPy holds
each component below ``atol + rtol |y_i|`` with ``atol = 1e-3 rtol``.  After ~30
nutation periods the global error is allowed 10 such local errors (seen: 0.2–0.5 for
heyoka and DOP853; Radau's error estimate is conservative, seen: 0.005).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from gyrocompass.model import Scenario
from gyrocompass.solvers import Trajectory, simulate

DURATION = 0.05  # 29 nutation periods
STEP = 1e-3
GROWTH = 10.0  # global / local error allowed (see the module notes)


def _columns(tr: Trajectory) -> np.ndarray:
    assert tr.completed, tr.message
    return np.column_stack(
        [tr.alpha, tr.beta, tr.alpha_rate, tr.beta_rate, tr.latitude, tr.speed, tr.course]
    )


def _compare(sc: Scenario, cases: list[tuple[str, float]], *, seven: bool) -> None:
    ref = _columns(simulate(sc, duration=DURATION, tolerance=1e-15, output_step=STEP))
    # heyoka's error scale: the largest integrated state (latitude, course; v/R is tiny).
    scale = max(1.0, np.abs(ref[:, [4, 6]]).max()) if seven else 1.0
    for solver, tol in cases:
        got = _columns(
            simulate(sc, duration=DURATION, tolerance=tol, output_step=STEP, solver=solver)
        )
        err = np.abs(got - ref).max(axis=0)
        # Gimbal angles and rates.
        allowed = GROWTH * tol * (scale if solver == "taylor" else 1.0)
        assert np.all(err[:4] < allowed), (solver, tol, err[:4], allowed)
        # The ship's state (latitude, speed, course): near rounding of the values.
        assert np.all(err[4:] < GROWTH * tol * np.abs(ref[:, 4:]).max(axis=0) + 1e-13)


def test_solvers_agree_on_the_papers_example(paper_scenario: Scenario) -> None:
    _compare(paper_scenario, [("taylor", 1e-12), ("dop853", 1e-12), ("radau", 1e-8)], seven=False)


def test_solvers_agree_on_a_voyage(voyage_scenario: Scenario) -> None:
    """A turn, a speed change, latitude following and a heave harmonic: 7 states."""
    _compare(voyage_scenario, [("taylor", 1e-12), ("dop853", 1e-11), ("radau", 1e-8)], seven=True)


def test_voyage_ship_state_is_exact(voyage_scenario: Scenario) -> None:
    """Course and speed follow the legs; latitude integrates v cos K / R."""
    sc = voyage_scenario
    tr = simulate(sc, duration=DURATION, tolerance=1e-14, output_step=STEP)
    base, radius = sc.base, sc.earth.radius
    k0, v0 = base.course, base.speed

    def course(t: float) -> float:
        return k0 + 0.1 * min(max(t - 0.01, 0.0), 0.02)

    def speed(t: float) -> float:
        return v0 + 5.0 * min(max(t - 0.03, 0.0), 0.02)

    # Piecewise-linear course and speed: exact up to the rounding of the values.
    np.testing.assert_allclose(tr.course, [course(t) for t in tr.t], rtol=1e-14)
    np.testing.assert_allclose(tr.speed, [speed(t) for t in tr.t], rtol=1e-14)
    dlat, _ = quad(
        lambda t: speed(t) * math.cos(course(t)) / radius,
        0.0,
        DURATION,
        points=[0.01, 0.03, 0.05],
        epsabs=1e-18,
        epsrel=1e-13,
    )
    # The latitude change (2e-7 rad) to 1e-9 of itself: heyoka's error on the latitude
    # state is ~1e-14 absolute (the tolerance times the largest state), 1e-16 relative.
    assert tr.latitude[-1] - base.latitude == pytest.approx(dlat, rel=1e-9)

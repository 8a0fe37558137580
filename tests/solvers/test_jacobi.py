"""The Jacobi integral is conserved on a steadily moving base, to the solver's tolerance.

With constant ω0 and a the reduced equations are autonomous and
:math:`h = \\sum\\dot q\\,\\partial\\mathcal R/\\partial\\dot q - \\mathcal R + V` is a
first integral.  Its drift over 0.5 s (290 nutation periods) measures the integration
error and must shrink in proportion to the tolerance.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np
import pytest

from gyrocompass.equations import _generated as gen
from gyrocompass.equations import base_kinematics
from gyrocompass.model import InitialState, Rotor, Scenario
from gyrocompass.solvers import Trajectory, simulate

DURATION = 0.5


def _jacobi(sc: Scenario, y: Any, m: Any = np) -> Any:
    kin = base_kinematics(sc)
    inst = sc.instrument
    return gen.jacobi_integral(
        m,
        *y,
        *kin.rates,
        *kin.acceleration,
        inst.equatorial_inertia,
        inst.angular_momentum,
        inst.pendulosity,
        sc.earth.gravity,
    )[0]


def _gradient_norm(sc: Scenario) -> float:
    """|∇h|₁ with respect to (α, β, α̇, β̇) at the initial state (complex step)."""
    y0 = np.array(sc.initial.as_tuple(), dtype=complex)
    return float(sum(abs(_jacobi(sc, y0 + 1e-30j * np.eye(4)[k]).imag / 1e-30) for k in range(4)))


def _drift(sc: Scenario, tr: Trajectory) -> float:
    assert tr.completed, tr.message
    h = _jacobi(sc, (tr.alpha, tr.beta, tr.alpha_rate, tr.beta_rate))
    return float(np.max(np.abs(h - h[0])))


def _bound(sc: Scenario, tol: float, duration: float) -> float:
    """A loose ceiling on the drift: one local error per nutation period.  Each step's
    error is held below tol (absolute, the states being < 1), a state error δ moves h
    by at most |∇h|₁δ, and non-symplectic errors in h may add up over the run.  The
    sharp statement is the proportionality to tol tested below.  The floor is the
    rounding of h itself, 10 eps |h|."""
    h0 = abs(_jacobi(sc, sc.initial.as_tuple(), math))
    inst = sc.instrument
    periods = duration * inst.angular_momentum / (2.0 * math.pi * inst.equatorial_inertia)
    return _gradient_norm(sc) * tol * periods + 10.0 * np.finfo(float).eps * h0


def test_heyoka_conserves_the_jacobi_integral(paper_scenario: Scenario) -> None:
    drifts = {}
    for tol in (1e-8, 1e-10, 1e-12, 1e-14):
        tr = simulate(paper_scenario, duration=DURATION, tolerance=tol, output_step=1e-3)
        drifts[tol] = _drift(paper_scenario, tr)
        assert drifts[tol] < _bound(paper_scenario, tol, DURATION), (tol, drifts[tol])
    # Error ∝ tolerance: 100× tighter gives ~100× smaller drift (20× demanded), until
    # rounding (1e-14 is at the floor, so it is not in the ratio).
    assert drifts[1e-8] > 20 * drifts[1e-10]
    assert drifts[1e-10] > 20 * drifts[1e-12]


def test_dop853_conserves_the_jacobi_integral(paper_scenario: Scenario) -> None:
    drifts = {}
    for tol in (1e-8, 1e-10):
        tr = simulate(
            paper_scenario, duration=DURATION, tolerance=tol, output_step=1e-3, solver="dop853"
        )
        drifts[tol] = _drift(paper_scenario, tr)
        assert drifts[tol] < _bound(paper_scenario, tol, DURATION), (tol, drifts[tol])
    assert drifts[1e-8] > 20 * drifts[1e-10]


def test_the_jacobi_check_sees_a_wrong_equation(paper_scenario: Scenario) -> None:
    """A 1e-4 relative error in H (the largest term) breaks conservation by far more than
    the bound: the check is not blind.  (h is evaluated with the true H.)"""
    rotor = paper_scenario.instrument.rotor
    wrong = Rotor(
        rotor.axial_inertia * (1 + 1e-4), rotor.equatorial_inertia, rotor.spin_rate, mass=rotor.mass
    )
    sc_wrong = replace(paper_scenario, instrument=replace(paper_scenario.instrument, rotor=wrong))
    tr = simulate(sc_wrong, duration=0.05, tolerance=1e-14, output_step=1e-4)
    h = _jacobi(paper_scenario, (tr.alpha, tr.beta, tr.alpha_rate, tr.beta_rate))
    assert np.max(np.abs(h - h[0])) > 100 * _bound(paper_scenario, 1e-14, 0.05)


@pytest.mark.parametrize("solver", ["taylor", "dop853"])
def test_jacobi_integral_of_a_lively_motion(paper_scenario: Scenario, solver: str) -> None:
    """Large tilt and rates (the nutation cone is 50 times wider): the same bound."""
    sc = replace(
        paper_scenario,
        initial=InitialState(alpha=0.3, beta=0.2, alpha_rate=0.5, beta_rate=-0.3),
    )
    tol = 1e-10
    tr = simulate(sc, duration=0.1, tolerance=tol, output_step=1e-3, solver=solver)
    assert _drift(sc, tr) < _bound(sc, tol, 0.1)

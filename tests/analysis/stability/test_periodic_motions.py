"""The periodic motions next to the direct resonance at the nutation frequency: damped
Newton shooting and continuation in amplitude, checked against the exact solution
(``simulate``, which integrates the equations of motion without the variational
system) and against Newton's method where it converges alone."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from gyrocompass import InitialState, SimulationSettings, simulate
from gyrocompass.analysis.stability import (
    Excitation,
    PeriodicSystem,
    classify,
    floquet,
    periodic_motions,
)
from gyrocompass.analysis.stability.monodromy import continue_orbits
from gyrocompass.model import Scenario
from gyrocompass.paper.example import paper_scenario

# Next to nu = omega_n (3648.3016 rad/s) on the paper's example, sway.
NEAR_DIRECT = Excitation("sway", 0.01, 3648.3018213842156)
COEXISTING = Excitation("sway", 1e-3, 3648.3018785)


def _run(sc: Scenario, ex: Excitation, start: np.ndarray, periods: int, solver: str = "taylor"):  # type: ignore[no-untyped-def]
    shaken = replace(
        sc,
        base=replace(sc.base, harmonics=(ex.base_term(),)),
        initial=InitialState(*start),
        simulation=SimulationSettings(
            duration=periods * ex.period, output_step=ex.period, tolerance=1e-15, solver=solver
        ),
    )
    return simulate(shaken)


def _state(run, k: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    return np.array([run.alpha[k], run.beta[k], run.alpha_rate[k], run.beta_rate[k]])


def test_the_periodic_motion_next_to_the_direct_resonance_is_found() -> None:
    # The undamped 6-step shooting gave up here ("no periodic motion", residual 9.4e-7,
    # and an exponent 2.7e-9 1/s of a motion that was not periodic).
    sc = paper_scenario()
    res = floquet(sc, NEAR_DIRECT)
    assert res.converged and res.verdict == "stable"
    assert res.orbit_residual < 1e-15
    # The exact solution (SciPy's DOP853, not the variational system) from the motion's
    # start returns to it after one period: measured 7e-18 rad and 3e-14 rad/s, DOP853's
    # own error at 1e-15 on a 2.1 rad/s nutation rate (the old shooting's last iterate
    # missed by 9.4e-7).
    run = _run(sc, NEAR_DIRECT, res.orbit_start, 1, solver="dop853")
    miss = np.abs(_state(run, 1) - res.orbit_start)
    assert np.max(miss[:2]) < 1e-15 and np.max(miss[2:]) < 1e-12
    # It is the forced nutation, 6e-4 rad about the rest point Newton started from.
    rest = np.array(PeriodicSystem.of(sc, NEAR_DIRECT).rest)
    assert np.max(np.abs(res.orbit_start[:2] - rest[:2])) > 5e-4


def test_three_periodic_motions_coexist_with_their_stabilities() -> None:
    sc = paper_scenario()
    found = periodic_motions(sc, COEXISTING)
    assert [m.verdict for m in found.motions] == ["unstable", "unstable", "stable"]
    assert found.verdict == "stable and unstable periodic motions coexist"
    small, saddle, large = found.motions
    assert small.beta_amplitude < saddle.beta_amplitude < large.beta_amplitude
    # The path from the quiet base turns back once (the fold where the small and the
    # saddle motions meet) and goes on through zero amplitude to the far side.
    assert len(found.continuation.turning_points) == 1
    assert 1.0 < found.continuation.turning_points[0] < 1.5
    # The small one is inside the sum combination tongue: a quadruple of complex
    # multipliers off the unit circle (1 +- 7.9e-11), at 4.6e-8 1/s; the saddle has a
    # real pair (1 +- 2.4e-7); the large one's moduli are 1 to its margin.
    mu = small.floquet.multipliers
    assert np.all(np.abs(mu.imag) > 1e-7)
    assert small.floquet.largest_exponent == pytest.approx(4.6e-8, rel=0.03)
    mu = saddle.floquet.multipliers
    assert abs(mu[0].imag) < 1e-12 and mu[0].real > 1.0 + 1e-7
    assert large.floquet.spectral_radius - 1.0 < large.floquet.margin
    # The small motion is the one Newton's method finds from the rest point alone (it
    # converges there in 4 steps): continuation and the direct shooting agree on it.
    direct = found.from_rest
    assert direct.converged
    on_path = found.continuation.solutions[0].start
    np.testing.assert_allclose(on_path, direct.orbit_start, rtol=0, atol=1e-9)


def test_the_saddle_motion_departs_at_its_floquet_exponent() -> None:
    # The exact solution from the saddle motion, disturbed by 1e-7 along its unstable
    # Floquet mode, sampled once a period over 60 s: the disturbance's component on that
    # mode (its left eigenvector) grows at the largest exponent, 1.39e-4 1/s.
    sc = paper_scenario()
    saddle = periodic_motions(sc, COEXISTING).motions[1].floquet
    w, right = np.linalg.eig(saddle.monodromy)
    k = int(np.argmax(np.abs(w)))
    left = np.linalg.inv(right)[k]
    vec = np.real(right[:, k]) / np.max(np.abs(right[:, k]))
    periods = int(60.0 / COEXISTING.period)
    base = _run(sc, COEXISTING, saddle.orbit_start, periods)
    moved = _run(sc, COEXISTING, saddle.orbit_start + 1e-7 * vec, periods)
    diff = np.array(
        [moved.alpha - base.alpha, moved.beta - base.beta,
         moved.alpha_rate - base.alpha_rate, moved.beta_rate - base.beta_rate]
    )  # fmt: skip
    c = np.abs(left @ diff)
    rate = np.polyfit(base.t, np.log(c), 1)[0]
    # The growth over 60 s is 0.8 %; the fit's error, measured at 6e-5 relative (9e-5 and
    # 7.5e-4 with a disturbance of 1e-8, whose integration noise is larger), is bounded
    # here by 2e-3.
    assert rate == pytest.approx(saddle.largest_exponent, rel=2e-3)


def test_the_continuation_says_how_far_it_got() -> None:
    # The path to the motion at NEAR_DIRECT turns back at 0.086 of the amplitude and
    # reaches it only through zero amplitude (the free nutation), from the far side.
    # Without the half-period mirror the path ends there, having found nothing, and
    # says so: what floquet() then reports, beside Newton's last miss, instead of an
    # exponent.
    sc = paper_scenario()
    ps = PeriodicSystem.of(sc, NEAR_DIRECT)
    nu = NEAR_DIRECT.angular_frequency
    found = continue_orbits(ps.flow(), ps._scaled_parameters, ps.period, ps.rest, (1, 1, nu, nu))
    assert found.solutions == () and found.stopped == "the path returned to zero amplitude"
    assert len(found.turning_points) == 1 and 0.08 < found.turning_points[0] < 0.09
    assert found.reached == pytest.approx(found.turning_points[0], rel=1e-6)
    # With it the motion is found: one, stable.
    assert [m.verdict for m in ps.periodic_motions(ps.flow()).motions] == ["stable"]


def test_the_margin_does_not_hide_the_combination_instability() -> None:
    # The motion continued from the rest point at COEXISTING grows at 4.6e-8 1/s
    # (rho - 1 = 7.95e-11, the same to 7e-13 from tolerance 1e-15 to 1e-11; the exact
    # solution's disturbance grows at 4.54e-8, test_combination.py).  With the condition
    # number taken in rad and rad/s (3189) the margin was 2.0e-10 and the verdict
    # "stable"; with the rates over the nutation frequency (2.8) it is 1.8e-13.
    res = floquet(paper_scenario(), COEXISTING)
    assert res.verdict == "unstable"
    assert res.margin < 1e-12 < res.spectral_radius - 1.0


def test_no_exponent_without_a_periodic_motion() -> None:
    # A monodromy of a shooting that did not converge gives no exponent: NaN, and null
    # in the JSON, with the verdict "no periodic motion" (the chart's cells, the paper's
    # claims and the sweep's outputs read these).
    m = np.diag([1.0 + 1e-9, 1.0 / (1.0 + 1e-9), 1.0, 1.0])
    res = classify(m, 1.0, tolerance=1e-15, steps=5, converged=False, reason="stuck")
    assert res.verdict == "no periodic motion" and not res.stable
    assert math.isnan(res.largest_exponent) and np.all(np.isnan(res.exponents))
    data = res.to_dict()
    assert data["largest_exponent_1_s"] is None and data["reason"] == "stuck"

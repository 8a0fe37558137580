"""Drift measured on sampled signals and on the exact solution."""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import drift as dr
from gyrocompass.model import InitialState, InputError
from gyrocompass.paper.example import paper_scenario

W = 3648.3  # rad/s, a nutation-like frequency for the synthetic signals


def _signal(t: np.ndarray, slope: float) -> np.ndarray:
    """A drift under a nutation far larger than it, with a harmonic and a secular term."""
    return (
        2e-4
        + slope * t
        + 3e-4 * np.sin(W * t + 0.7)
        + 2e-8 * np.cos(2 * W * t)
        + 5e-9 * t * np.cos(W * t + 0.3)
    )


def test_fit_recovers_a_drift_under_a_large_nutation() -> None:
    t = np.arange(0, 50_001) * (2 * math.pi / W / 16)  # ~3100 periods
    x = _signal(t, -1e-11)
    fit = dr.fit_drift(t, x, frequency=W)
    # The model contains the signal exactly: the residual is rounding (1e-19 relative to
    # the 3e-4 amplitude, ~1e-20 rad), and so is the error of the slope.
    assert fit.slope == pytest.approx(-1e-11, abs=1e-15)
    assert fit.uncertainty < 1e-14
    # A straight line alone is biased by the oscillation (up to ~6 A/(w T^2)).
    line = dr.fit_drift(t, x)
    assert abs(line.slope + 1e-11) > 100 * abs(fit.slope + 1e-11)


def test_formal_uncertainty_of_white_noise() -> None:
    rng = np.random.default_rng(7)
    n, sigma = 20_000, 1e-9
    t = np.linspace(0.0, 2.0, n)
    fits = [
        dr.fit_drift(t, 3e-8 * t + sigma * rng.standard_normal(n), frequency=W) for _ in range(3)
    ]
    # Least-squares slope of white noise: sigma * sqrt(12 / (n T^2)); the harmonic
    # regressors are nearly orthogonal to the line and change it by ~1e-3.
    expected = sigma * math.sqrt(12.0 / (n * 4.0))
    for f in fits:
        assert f.formal_uncertainty == pytest.approx(expected, rel=0.05)
        assert abs(f.slope - 3e-8) < 5 * f.uncertainty


def test_window_spread_sees_curvature() -> None:
    # A quadratic drift has no single slope: the spread of the sub-window slopes shows it
    # even though the formal error (of a perfect-looking fit to a smooth signal) is tiny.
    t = np.linspace(0.0, 1.0, 10_000)
    fit = dr.fit_drift(t, 1e-9 * t**2, frequency=W)
    assert fit.slope == pytest.approx(1e-9, rel=1e-6)  # the mean rate over the window
    assert fit.window_spread > 10 * fit.formal_uncertainty
    assert fit.uncertainty == fit.window_spread


def test_fit_input_errors() -> None:
    t = np.linspace(0.0, 1.0, 1000)
    with pytest.raises(InputError, match="equal length"):
        dr.fit_drift(t, t[:-1])
    with pytest.raises(InputError, match="windows must be at least 2; got 1"):
        dr.fit_drift(t, t, windows=1)
    with pytest.raises(InputError, match="at least 128 samples"):
        dr.fit_drift(t[:100], t[:100])
    with pytest.raises(InputError, match="frequency must be a positive number"):
        dr.fit_drift(t, t, frequency=-1.0)


def test_exact_drift_input_errors_come_before_integration() -> None:
    s = paper_scenario(InitialState(0.0, 0.0, 0.01, 0.0))
    with pytest.raises(InputError, match="output_step must resolve the nutation"):
        dr.exact_drift(s, duration=0.1, output_step=1e-3)
    with pytest.raises(InputError, match="duration must span at least 16 nutation periods"):
        dr.exact_drift(s, duration=0.01)
    with pytest.raises(InputError, match="more than 4000000"):
        dr.exact_drift(s, duration=1e3)
    with pytest.raises(InputError, match=r"simulation\.tolerance"):
        dr.exact_drift(s, duration=0.1, tolerance=1e-20)
    with pytest.raises(InputError, match="order must be 1 or 2; got 3"):
        dr.approximate_drift(s, order=3)


@cache
def _paper_measurement(tolerance: float) -> dr.DriftMeasurement:
    s = paper_scenario(InitialState(0.0, 0.0, 0.5, -0.3))
    return dr.exact_drift(s, duration=0.3, tolerance=tolerance)


def test_parts_of_the_exact_drift() -> None:
    m = _paper_measurement(1e-16)
    s = paper_scenario(InitialState(0.0, 0.0, 0.5, -0.3))
    first = dr.approximate_drift(s, order=1, duration=m.duration, output_step=m.output_step)
    for q in ("alpha", "beta"):
        # Zero-rate run: the precession of the zeroth-order torque, which the corrected
        # first approximation follows with its slow evolution (error second order in
        # the torque: relative 1e-6 allowed).
        zero, pred = getattr(m, f"{q}_zero"), getattr(first, f"{q}_zero").slope
        assert abs(zero.slope - pred) <= 4 * zero.uncertainty + 1e-6 * abs(pred)
        # The parts add up: nutation = run - zero, and even + odd = nutation.
        run, nut = getattr(m, q), getattr(m, f"{q}_nutation")
        assert nut.slope == pytest.approx(run.slope - zero.slope, abs=4 * run.uncertainty)
        even, odd = getattr(m, f"{q}_even"), getattr(m, f"{q}_odd")
        assert even.slope + odd.slope == pytest.approx(nut.slope, abs=1e-3 * abs(nut.slope))
        # The odd part is the first approximation's (stiffness on the centre offset).
        pred_odd = getattr(first, f"{q}_odd").slope
        assert abs(odd.slope - pred_odd) <= 4 * odd.uncertainty + 3e-4 * abs(pred_odd)


def test_integration_error_is_below_the_measured_uncertainty() -> None:
    # The even part (second order, ~1e-12 rad/s here) at two tolerances of the Taylor
    # integrator: the difference must be within the quoted uncertainties.
    a, b = _paper_measurement(1e-16), _paper_measurement(1e-15)
    for q in ("alpha", "beta"):
        x, y = getattr(a, f"{q}_even"), getattr(b, f"{q}_even")
        assert abs(x.slope - y.slope) <= 4 * math.hypot(x.uncertainty, y.uncertainty)
        assert abs(x.slope) > 20 * x.uncertainty  # and the drift is well above them


def test_default_sampling_resolves_the_nutation() -> None:
    m = _paper_measurement(1e-16)
    omega = ap.first_approximation(paper_scenario()).nutation_frequency
    assert m.nutation_frequency == pytest.approx(omega, rel=1e-12)
    assert m.output_step == pytest.approx(2 * math.pi / omega / dr.SAMPLES_PER_PERIOD, rel=1e-12)
    assert m.source == "exact" and m.solver == "taylor"


def test_one_factorisation_serves_every_signal() -> None:
    # Signals of very different size fitted together give each the fit it gets alone,
    # and that fit is the least-squares solution of NumPy's SVD-based solver.
    rng = np.random.default_rng(7)
    w = 3648.3
    t = np.arange(4096) * (2 * np.pi / w / 16)
    big = 3.9e-5 * t + 2e-6 * np.sin(w * t) + 1e-9 * rng.standard_normal(t.size)
    small = -1e-15 * t + 3e-13 * np.cos(2 * w * t) + 1e-19 * rng.standard_normal(t.size)
    both = dr.fit_drifts(t, [big, small], frequency=w)
    for x, fit in zip((big, small), both, strict=True):
        alone = dr.fit_drift(t, x, frequency=w)
        # Not bit for bit: LAPACK blocks the factorisation by the matrix's width.
        assert fit.slope == pytest.approx(alone.slope, rel=1e-9)
        assert fit.uncertainty == pytest.approx(alone.uncertainty, rel=1e-6)
        cols = [np.ones_like(t), t - t[0]]
        for k in (1, 2, 3):
            cols += [np.cos(k * w * (t - t[0])), np.sin(k * w * (t - t[0]))]
        cols += [(t - t[0]) * np.cos(w * (t - t[0])), (t - t[0]) * np.sin(w * (t - t[0]))]
        a = np.column_stack(cols)
        s = np.max(np.abs(a), axis=0)
        coef = np.linalg.lstsq(a / s, x, rcond=None)[0] / s
        resid = x - a @ coef
        # Two backward-stable solvers of a well-conditioned (column-scaled) problem agree
        # to a few ulps of the data over the slope's lever arm t_end.
        assert abs(fit.slope - coef[1]) <= 1e-12 * np.max(np.abs(x)) / t[-1]
        assert fit.rms_residual == pytest.approx(np.sqrt(np.mean(resid**2)), rel=1e-6)

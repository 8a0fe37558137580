"""The averaging analysis of the gyrocompass on a vibrating base, checked against an
independent Floquet computation of the full equations, finite differences of the exact
Jacobian, and the exact solution."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from floquet_oracle import floquet
from gyrocompass.analysis import modes
from gyrocompass.analysis.approximation.drift import fit_drift
from gyrocompass.analysis.stability import Excitation, slow_floquet
from gyrocompass.analysis.stability.vibration import (
    compare_with_exact,
    floquet_exponent,
    predicted_boundaries,
    rectified_error,
    vibration_analysis,
)
from gyrocompass.analysis.steady.linearise import Conditions, state_matrix
from gyrocompass.model import Harmonic, InitialState, InputError
from gyrocompass.paper.example import paper_scenario
from gyrocompass.solvers import simulate

PRINCIPAL = "principal 2ω[nutation]"


@pytest.fixture(scope="module")
def heave():  # type: ignore[no-untyped-def]
    return vibration_analysis(paper_scenario(), "heave")


@pytest.fixture(scope="module")
def sway():  # type: ignore[no-untyped-def]
    return vibration_analysis(paper_scenario(), "sway")


def test_state_matrix_is_the_exact_linearisation(heave) -> None:  # type: ignore[no-untyped-def]
    # Two derivations of f_y: symbolic differentiation of the generated text here, dual
    # numbers through it in modes(); they agree to rounding of the largest entry.
    a = modes(paper_scenario()).state_matrix
    assert np.max(np.abs(heave.linearisation.a0 - a)) < 1e-12 * np.max(np.abs(a))


def test_second_derivatives_against_finite_differences(heave) -> None:  # type: ignore[no-untyped-def]
    lin = heave.linearisation
    cond = Conditions.of(heave.scenario)
    y = np.array([lin.equilibrium.alpha, lin.equilibrium.beta, 0.0, 0.0])
    # Central differences of the dual-number Jacobian: error ~ h² f''' (h = 1e-6 rad,
    # rad/s), rounding ~ eps*|A|/h ~ 1e-6 of the largest entry.
    h = 1e-6
    for b in range(4):
        dy = np.eye(4)[b] * h
        fd = (state_matrix(cond, y + dy) - state_matrix(cond, y - dy)) / (2 * h)
        scale = np.max(np.abs(lin.f_yy)) + 1.0
        assert np.max(np.abs(fd - lin.f_yy[:, :, b])) < 1e-5 * scale
    for k in range(3):  # the base acceleration a0x, a0y, a0z
        da = np.eye(3)[k] * 1e-3
        up = replace(cond, acceleration=tuple(np.array(cond.acceleration) + da))
        down = replace(cond, acceleration=tuple(np.array(cond.acceleration) - da))
        fd = (state_matrix(up, y) - state_matrix(down, y)) / 2e-3
        # f_y is linear in the acceleration: the difference is exact to rounding.
        assert np.max(np.abs(fd - lin.f_yp[:, :, 6 + k])) < 1e-9 * np.max(np.abs(lin.f_yp)) + 1e-12


def test_resonance_map_of_the_paper_example(heave) -> None:  # type: ignore[no-untyped-def]
    m = modes(paper_scenario())
    w_n, w_s = m.nutation_angular_frequency, m.slow_angular_frequency
    freq = {r.label: r.frequency for r in heave.first_order()}
    assert freq[PRINCIPAL] == pytest.approx(2 * w_n, rel=1e-12)
    assert freq["principal 2ω[slow]"] == pytest.approx(2 * w_s, rel=1e-9)
    assert freq["combination (ω[nutation] + ω[slow])"] == pytest.approx(w_n + w_s, rel=1e-12)
    assert freq["combination (ω[nutation] − ω[slow])"] == pytest.approx(w_n - w_s, rel=1e-12)
    # The difference resonance of the gyroscopic pair stays closed, the sum one opens.
    assert heave.resonance("combination (ω[nutation] − ω[slow])").tongue(1.0) is None
    assert heave.resonance("combination (ω[nutation] + ω[slow])").tongue(1.0) is not None


def test_principal_nutation_tongue_against_floquet(heave) -> None:  # type: ignore[no-untyped-def]
    # Inside the predicted tongue (2 % of its width from each edge) the exact monodromy
    # has a multiplier off the unit circle, outside (2 % beyond) none; the exponent at
    # the centre agrees to 1e-6 relative (the averaging error is O(eps) relative,
    # eps ~ growth/omega_n ~ 1e-7 here).
    sc = paper_scenario()
    r = heave.resonance(PRINCIPAL)
    t = r.tongue(100.0)
    assert t is not None
    exact = floquet(sc, "heave", t.centre, 100.0)
    assert exact.exponent == pytest.approx(t.growth_rate, rel=1e-6)
    # Reciprocal pairs: the multipliers' product is 1 (a conservative system).
    assert abs(np.prod(exact.multipliers) - 1.0) < 1e-10
    noise = 1e-6 * t.growth_rate
    assert floquet(sc, "heave", t.lower + 0.02 * t.width, 100.0).exponent > 100 * noise
    assert floquet(sc, "heave", t.upper + 0.02 * t.width, 100.0).exponent < noise


def test_slow_tongue_against_the_reduced_floquet_analysis(heave) -> None:  # type: ignore[no-untyped-def]
    # Heave modulates the pendulous moment: at 2 ws the north-seeking mode is excited
    # parametrically.  One period is 4.7 h; slow_floquet (the reduced model, the
    # precession equations of the same equations of motion) is the exact analysis here,
    # to its error bar (3e-12 1/s).  First-order averaging is first order in the
    # amplitude: it puts the growth 0.11 % high (6.789063e-6 against 6.781577e-6 1/s),
    # so it must lie above the exact value by 0.05 to 0.2 %; and 20 % of a width beyond
    # the predicted edge the motion must be stable.
    sc = paper_scenario()
    t = heave.resonance("principal 2ω[slow]").tongue(1.0)
    assert t is not None
    inside = slow_floquet(sc, Excitation("heave", 1.0, t.centre))
    assert inside.verdict == "unstable"
    assert inside.exponent_error < 1e-6 * t.growth_rate
    assert 5e-4 < t.growth_rate / inside.largest_exponent - 1.0 < 2e-3
    outside = slow_floquet(sc, Excitation("heave", 1.0, t.upper + 0.2 * t.width))
    assert outside.verdict == "stable"


@pytest.mark.slow
def test_the_response_term_is_needed_and_the_boundary_converges() -> None:
    # Without the periodic response in the coefficients the growth at the centre is off
    # by 1.3e-3 relative at every amplitude; with it the difference falls with the
    # amplitude, like its square (8e-9 at 100 m/s², under 1e-9 at 30 m/s²).
    sc = paper_scenario()

    def exact(nu: float, eps: float) -> float:
        return floquet(sc, "heave", nu, eps).exponent

    diffs = {}
    for response in (True, False):
        r = vibration_analysis(sc, "heave", response=response).resonance(PRINCIPAL)
        for eps in (100.0, 30.0):
            c = compare_with_exact(r, eps, exact, tolerance=1e-2)
            diffs[response, eps] = abs(c.growth_difference)
            # Both edges are found within the bisection tolerance of the predicted ones.
            assert abs(c.exact_lower - c.predicted.lower) < 0.02 * c.predicted.width
            assert abs(c.exact_upper - c.predicted.upper) < 0.02 * c.predicted.width
    assert diffs[True, 100.0] < 1e-7
    # At 30 m/s² the difference is below what this oracle resolves: its exponent moves by
    # 2.6e-9 relative between frequencies one ulp apart (DOP853 at rtol 1e-13).  heyoka's
    # Floquet analysis (tolerance 1e-15) moves by 3e-10 there: it measures the growth at
    # the centre, which must have fallen well below the difference at 100 m/s² (the square
    # of the amplitude predicts 0.09 of it; measured 0.06-0.1).
    r = vibration_analysis(sc, "heave").resonance(PRINCIPAL)
    t = r.tongue(30.0)
    assert t is not None
    heyoka_growth = floquet_exponent(sc, "heave")(t.centre, 30.0)
    assert abs(t.growth_rate - heyoka_growth) / heyoka_growth < 0.15 * diffs[True, 100.0]
    assert diffs[False, 30.0] == pytest.approx(diffs[False, 100.0], rel=0.05)
    assert diffs[False, 30.0] > 1e-3


@pytest.mark.slow
@pytest.mark.parametrize(("axis", "bound"), [("sway", 1e-4), ("surge", 3e-4)])
def test_horizontal_excitation_growth_against_floquet(axis: str, bound: float) -> None:
    # docs/stability.md: at 100 m/s² the growth at the centre is within 4e-5 (sway) and
    # 1.2e-4 (surge) of the exact exponent; the bound leaves a factor 2.5.
    sc = paper_scenario()
    t = vibration_analysis(sc, axis).resonance(PRINCIPAL).tongue(100.0)
    assert t is not None
    exact = floquet(sc, axis, t.centre, 100.0).exponent
    assert abs(t.growth_rate / exact - 1.0) < bound


def test_direct_resonance_amplitude_against_simulation(sway) -> None:  # type: ignore[no-untyped-def]
    # At nu = omega_n + 5 rad/s the forced amplitude of alpha is eps*|y_hat_alpha| to first
    # order in eps (the next order is ~ the amplitude, 5e-6, relative), and
    # c*eps/|nu - omega_n| near the pole (the other poles add ~ 5/omega_n ~ 2e-3).
    sc = paper_scenario()
    eps, detune = 1.0, 5.0
    nu = sway.direct.frequency + detune
    lin = sway.linearisation
    start = np.array([lin.equilibrium.alpha, lin.equilibrium.beta, 0, 0])
    start = start + eps * lin.response(nu, sway.excitation(nu)).real
    run = replace(
        sc,
        base=replace(sc.base, harmonics=(Harmonic("sway", eps, 2 * math.pi / nu),)),
        initial=InitialState(*start),
    )
    tr = simulate(run, duration=0.02, output_step=2e-5, tolerance=1e-15)
    x = tr.alpha - lin.equilibrium.alpha
    design = np.column_stack([np.ones_like(tr.t), np.cos(nu * tr.t), np.sin(nu * tr.t)])
    coef, *_ = np.linalg.lstsq(design, x, rcond=None)
    measured = math.hypot(coef[1], coef[2])
    assert measured == pytest.approx(eps * abs(lin.response(nu, sway.excitation(nu))[0]), rel=1e-4)
    assert measured == pytest.approx(sway.direct.alpha_coefficient * eps / detune, rel=5e-3)


@pytest.mark.slow
def test_rectified_drift_against_the_exact_solution(sway) -> None:  # type: ignore[no-untyped-def]
    # 50 m/s² of sway at 1 Hz; the drift rate at t = 0 from slopes over 10 s and 20 s
    # (a drift rate that changes linearly in the window extrapolates exactly). The
    # prediction neglects O(eps^4) and terms of relative order omega_s*T ~ 4e-3.
    sc = paper_scenario()
    nu, eps = 2 * math.pi, 50.0
    pred = rectified_error(sway, nu, eps)
    lin = sway.linearisation
    start = np.array([lin.equilibrium.alpha, lin.equilibrium.beta, 0, 0])
    start = start + eps * lin.response(nu, sway.excitation(nu)).real
    run = replace(
        sc,
        base=replace(sc.base, harmonics=(Harmonic("sway", eps, 2 * math.pi / nu),)),
        initial=InitialState(*start),
    )
    step = 2 * math.pi / sway.nutation_frequency  # strobes the nutation out
    tr = simulate(run, duration=20.0, output_step=step, tolerance=1e-15)
    half = tr.t <= 10.0
    rates = []
    for x in (tr.alpha, tr.beta):
        full = fit_drift(tr.t, x, frequency=nu, harmonics=3).slope
        part = fit_drift(tr.t[half], x[half], frequency=nu, harmonics=3).slope
        rates.append(2 * part - full)
    # Measured 1.66459e-9 against 1.66062e-9 rad/s predicted (+0.24 %).
    assert rates[1] == pytest.approx(pred.drift[1], rel=1e-2)
    # The azimuth drift, 23 times smaller, is measured 21.21 % above the prediction
    # (8.6715e-11 against 7.1541e-11 rad/s): a discrepancy not accounted for here (see
    # docs/stability.md).  The measurement itself is stable to 4e-5 relative (windows
    # of 10, 20 and 40 s, 3 or 5 harmonics fitted), so the ratio is held to 1e-3: a
    # change in the prediction or in the exact drift shows.
    assert rates[0] / pred.drift[0] == pytest.approx(1.2121, rel=1e-3)


def test_predicted_boundaries_for_a_chart(heave) -> None:  # type: ignore[no-untyped-def]
    curves = predicted_boundaries(heave, [0.5, 1.0, 2.0], frequency_range=(7000.0, 8000.0))
    assert [c.label for c in curves] == [PRINCIPAL]
    (c,) = curves
    # The curve starts at the tongue's tip: zero width at zero amplitude, at the
    # resonance frequency (the chart drew it from its first non-zero amplitude).
    assert (
        c.amplitudes[0] == 0.0 and c.lower[0] == c.upper[0] == heave.resonance(PRINCIPAL).frequency
    )
    assert c.legend == "averaging, first order: 2ωn"
    widths = np.array(c.upper[1:]) - np.array(c.lower[1:])
    # First order: the width is proportional to the amplitude.
    assert widths / np.array(c.amplitudes[1:]) == pytest.approx(widths[0] / 0.5, rel=1e-6)


def test_bad_inputs(heave) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(InputError, match="axis must be one of surge, sway, heave, roll"):
        vibration_analysis(paper_scenario(), "twist")
    with pytest.raises(InputError, match="frequency must be a positive number"):
        rectified_error(heave, -1.0, 1.0)
    with pytest.raises(InputError, match="closed"):
        compare_with_exact(
            heave.resonance("combination (ω[nutation] − ω[slow])"), 1.0, lambda n, e: 0.0
        )


def test_the_second_approximation_is_refused_where_incomplete() -> None:
    # A deck's attitude enters the base quantities nonlinearly: their second-order part
    # is not derived, so the second approximation is refused for roll, pitch and yaw
    # (and left out of the chart's curves).
    roll = vibration_analysis(paper_scenario(), "roll")
    with pytest.raises(InputError, match="order 2 needs the coefficients to order ε"):
        roll.resonance(PRINCIPAL).tongue(1e-3, order=2)
    assert predicted_boundaries(roll, [1e-3], frequency_range=(7000.0, 8000.0), order=2) == ()


@pytest.mark.parametrize("axis", ["roll", "pitch"])
def test_deck_oscillation_excitation(axis: str) -> None:
    # p_hat(nu) is fitted as a quadratic in nu from nu = 1, 2, 3: at nu = 5 it equals the
    # first harmonic sampled directly (the quadratic is exact to first order in A; the
    # central difference leaves ~A² = 1e-12 relative).
    from gyrocompass.analysis.stability.vibration import oscillation_excitation
    from gyrocompass.analysis.stability.vibration_linearisation import (
        _oscillation_first_harmonic,
    )

    sc = paper_scenario()
    p_hat = oscillation_excitation(sc, axis)
    direct = _oscillation_first_harmonic(sc, axis, 5.0)
    assert np.max(np.abs(p_hat(5.0) - direct)) < 1e-7 * np.max(np.abs(direct))
    # A roll or pitch A sin(nu t) turns the deck at A nu cos(nu t) about a horizontal axis
    # (the Earth rate's share is ~1e-4 smaller) and tilts gravity by g A in deck axes.
    rates, accel = p_hat(5.0)[:3], p_hat(5.0)[6:]
    assert np.linalg.norm(rates) == pytest.approx(5.0, rel=1e-3)
    assert abs(rates[2]) < 1e-3
    assert np.linalg.norm(accel[:2]) == pytest.approx(sc.earth.gravity, rel=1e-3)
    # A deck oscillation is a parametric excitation too: the principal nutation tongue.
    tongue = vibration_analysis(sc, axis).resonance(PRINCIPAL).tongue(1e-3)
    assert tongue is not None and tongue.width > 0.0


@pytest.mark.slow
@pytest.mark.parametrize(
    ("axis", "amplitude", "bound"), [("roll", 1e-3, 1e-4), ("pitch", 1e-3, 2e-3)]
)
def test_deck_oscillation_tongue_against_the_floquet_engine(
    axis: str, amplitude: float, bound: float
) -> None:
    # The package's Floquet engine (heyoka variational equations of the deck's periodic
    # system) against the averaging of the excitation sampled from the same system: the
    # growth at the centre of the principal nutation tongue, 9.567e-8 1/s for roll and
    # 8.17e-9 for pitch at 1 mrad (measured differences 3e-5 and 7e-4).
    sc = paper_scenario()
    t = vibration_analysis(sc, axis).resonance(PRINCIPAL).tongue(amplitude)
    assert t is not None
    exact = floquet_exponent(sc, axis)(t.centre, amplitude)
    assert abs(t.growth_rate / exact - 1.0) < bound


@pytest.mark.slow
def test_predicted_curves_on_the_chart(heave, tmp_path) -> None:  # type: ignore[no-untyped-def]
    from gyrocompass.analysis.stability import stability_chart
    from gyrocompass.plots import BoundaryCurve, plot_stability_chart

    (c,) = predicted_boundaries(heave, [5.0, 10.0], frequency_range=(7000.0, 8000.0))
    freq, amp = c.outline()
    assert list(amp) == [0.0, 5.0, 10.0, 10.0, 5.0, 0.0]
    freq = freq[1:-1]  # the tip at zero amplitude
    assert freq[1] < freq[0] < freq[3] < freq[2]  # the tongue widens with the amplitude
    # A 7 x 2 chart across the predicted tongue at 10 m/s²: the cells inside the
    # predicted edges are unstable, those outside stable, and the curve is drawn.
    centre = 0.5 * (freq[1] + freq[2])
    half = 0.5 * (freq[2] - freq[1])
    nus = centre + half * np.array([-1.6, -1.2, -0.8, 0.0, 0.8, 1.2, 1.6])
    chart = stability_chart(paper_scenario(), "heave", nus, [5.0, 10.0], workers=1)
    unstable = chart.largest_exponent[-1] > 1e-3 * heave.resonance(PRINCIPAL).growth_rate(
        centre, 10.0
    )
    assert list(unstable) == [False, False, True, True, True, False, False]
    curve = BoundaryCurve(c.legend, *c.outline())
    out = plot_stability_chart(chart, tmp_path / "chart.png", [curve])
    assert out.stat().st_size > 0


def test_a_damped_instrument_is_refused() -> None:
    # Damping moves A0's eigenvalues off the imaginary axis: the averaging is undefined.
    from gyrocompass.model import Damping

    sc = paper_scenario()
    damped = replace(sc, instrument=replace(sc.instrument, damping=Damping(tilt=1e-6)))
    with pytest.raises(InputError, match="needs the conservative instrument"):
        vibration_analysis(damped, "heave")

"""Floquet analysis and stability charts.

Oracles: the Mathieu equation's transition curves (SciPy's characteristic values), the
structure a conservative system imposes on its multipliers, and the exact nonlinear
simulation, whose disturbances must grow at the largest Floquet exponent inside a
tongue and stay bounded outside it.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np
import pytest
from scipy.special import mathieu_a, mathieu_b

from gyrocompass import InitialState, InputError, Rotor, Scenario, SimulationSettings, simulate
from gyrocompass.analysis import modes
from gyrocompass.analysis.stability import (
    Excitation,
    VariationalFlow,
    floquet,
    linear_periodic_system,
    periodic_floquet,
    slow_floquet,
)
from gyrocompass.analysis.stability.chart import (
    NOT_COMPUTED,
    STABLE,
    UNSTABLE,
    chart_grid,
    stability_chart,
)
from gyrocompass.analysis.stability.cost import FLOWS, floquet_cost
from gyrocompass.analysis.stability.vibration import vibration_analysis
from gyrocompass.paper import example


def mathieu(m: Any, t: Any, y: Any, p: Any) -> list[Any]:
    """y'' + (a - 2 q cos 2t) y = 0, p = (a, q): period pi."""
    return [y[1], -(p[0] - 2.0 * p[1] * m.cos(2.0 * t)) * y[0]]


def _mathieu_stable(flow: VariationalFlow, a: float, q: float) -> bool:
    return periodic_floquet(flow, [a, q], math.pi, [0.0, 0.0], find_orbit=False).stable


def _edge(flow: VariationalFlow, q: float, stable_a: float, unstable_a: float) -> float:
    while abs(unstable_a - stable_a) > 1e-11:
        mid = 0.5 * (stable_a + unstable_a)
        if _mathieu_stable(flow, mid, q):
            stable_a = mid
        else:
            unstable_a = mid
    return 0.5 * (stable_a + unstable_a)


@pytest.mark.parametrize("q", [0.5, 2.0])
def test_mathieu_transition_curves(q: float) -> None:
    # The tongues of y'' + (a - 2q cos 2t) y = 0 lie between b_m(q) and a_m(q) (m >= 1),
    # and below a_0(q).  The engine, given the equation as a generic periodic system,
    # must find those edges by its own verdict.  SciPy's characteristic values are
    # accurate to about 1e-12 here; the bisection stops at 1e-11 and the verdict's
    # margin (1e-13 in the multiplier) moves an edge by (margin/pi)^2 / slope, far
    # less: 1e-8 is a safe bound that still resolves the curves' q-dependence.
    flow = VariationalFlow(mathieu, 2, 2, 1e-15, "mathieu")
    a0, b1, a1, b2, a2 = (
        float(mathieu_a(0, q)),
        float(mathieu_b(1, q)),
        float(mathieu_a(1, q)),
        float(mathieu_b(2, q)),
        float(mathieu_a(2, q)),
    )
    found = [
        _edge(flow, q, a0 + 0.3 * (b1 - a0), a0 - 0.3),
        _edge(flow, q, a0 + 0.5 * (b1 - a0), b1 + 0.5 * (a1 - b1)),
        _edge(flow, q, a1 + 0.5 * (b2 - a1), b1 + 0.5 * (a1 - b1)),
        _edge(flow, q, a1 + 0.5 * (b2 - a1), b2 + 0.5 * (a2 - b2)),
        _edge(flow, q, a2 + 0.5, b2 + 0.5 * (a2 - b2)),
    ]
    np.testing.assert_allclose(found, [a0, b1, a1, b2, a2], rtol=0, atol=1e-8)


def test_mathieu_multipliers_structure() -> None:
    # tr A = 0, so det M = 1 exactly (Liouville); inside a tongue the multipliers are
    # real, mu and 1/mu; outside, a conjugate pair on the unit circle.
    flow = VariationalFlow(mathieu, 2, 2, 1e-15, "mathieu")
    inside = periodic_floquet(flow, [1.0, 0.3], math.pi, [0.0, 0.0], find_orbit=False)
    outside = periodic_floquet(flow, [2.5, 0.3], math.pi, [0.0, 0.0], find_orbit=False)
    assert not inside.stable and outside.stable
    assert inside.determinant_error < 1e-13 and outside.determinant_error < 1e-13
    mu = inside.multipliers
    assert abs(mu[0].imag) < 1e-12 and abs(mu[0].real * mu[1].real - 1.0) < 1e-13
    np.testing.assert_allclose(np.abs(outside.multipliers), 1.0, rtol=0, atol=1e-13)
    # The exponent is ln(rho)/T: for q -> 0 at a = 1 it tends to q/2 (first-order
    # averaging of the Mathieu equation); at q = 0.3 the next term is O(q^3).
    assert abs(inside.largest_exponent - 0.15) < 0.01


def _fast_top() -> Scenario:
    """The paper's instrument at 3000 rpm (nutation 547 rad/s; stable at rest): the
    heave's parametric excitation m l A / J_e is then large enough, relative to the
    nutation, for a tongue that grows within minutes of simulated time."""
    sc = example.paper_scenario()
    rotor = Rotor.cylinder(example.RADIUS, example.HEIGHT, 3000 * example.RPM, mass=example.MASS)
    return replace(sc, instrument=replace(sc.instrument, rotor=rotor))


def test_gyro_multipliers_are_reciprocal_and_det_one() -> None:
    sc = example.paper_scenario()
    wn = modes(sc).nutation_angular_frequency
    far = floquet(sc, Excitation("heave", 5.0, 1.37 * wn))
    tongue = floquet(sc, Excitation("heave", 5.0, 2.0 * wn))
    for res in (far, tongue):
        # Liouville for the Lagrangian system on its periodic orbit, and reciprocal pairs.
        assert res.determinant_error < 1e-12 and res.pairing_error < 1e-12
        assert res.orbit_residual < 1e-12
    assert far.stable and far.spectral_radius - 1.0 < far.margin
    assert not tongue.stable
    # The principal nutation tongue of a heave excitation: the parametric stiffness
    # m l A / J_e on beta gives, by first-order averaging of the two-degree-of-freedom
    # gyroscopic system, a growth rate m l A / (4 J_e omega_n) (to a few per cent: the
    # alpha-beta coupling of the nutation is not exactly circular).
    inst = sc.instrument
    predicted = inst.pendulosity * 5.0 / (4.0 * inst.equatorial_inertia * wn)
    assert abs(tongue.largest_exponent / predicted - 1.0) < 0.05


@pytest.mark.slow
@pytest.mark.parametrize("detuning", [0.0, 0.01])
def test_nonlinear_growth_inside_bounded_outside(detuning: float) -> None:
    sc = _fast_top()
    wn = modes(sc).nutation_angular_frequency
    ex = Excitation("heave", 50.0, 2.0 * wn * (1.0 + detuning))
    res = floquet(sc, ex)
    w, v = np.linalg.eig(res.monodromy)
    vec = np.real(v[:, int(np.argmax(np.abs(w)))])
    vec /= np.max(np.abs(vec))
    periods = int(400.0 / ex.period)
    runs = []
    for eps in (0.0, 1e-9):  # on the periodic motion, and disturbed along its worst mode
        y = res.orbit_start + eps * vec
        shaken = replace(
            sc,
            base=replace(sc.base, harmonics=(ex.base_term(),)),
            initial=InitialState(*y),
            simulation=SimulationSettings(
                duration=periods * ex.period, output_step=ex.period, tolerance=1e-15
            ),
        )
        runs.append(simulate(shaken))
    # Stroboscopic samples, one per period: the disturbance is rho^k times its start.
    dev = np.hypot(runs[1].alpha - runs[0].alpha, runs[1].beta - runs[0].beta)
    if detuning == 0.0:
        assert not res.stable
        grown = dev[-1] / dev[0]
        assert grown > 20.0
        sel = dev > 10.0 * dev[0]
        measured = np.polyfit(runs[0].t[sel], np.log(dev[sel]), 1)[0]
        # Linear regime (the disturbance stays below 1e-6 rad): the slope of ln|d| is the
        # exponent, to the fit's error over the sampled periods.
        assert abs(measured / res.largest_exponent - 1.0) < 1e-3
    else:
        assert res.stable
        assert np.max(dev) < 20.0 * dev[0]


def test_linear_periodic_system_of_heave() -> None:
    # Heave A sin(nu t) adds -m l A cos(beta*) sin(nu t)/J_e to d(beta_ddot)/d(beta) at
    # the rest point (the generalised force m(g - a) with a vertical a): the first sine
    # harmonic, and nothing else in A_1.
    sc = example.paper_scenario()
    wn = modes(sc).nutation_angular_frequency
    lps = linear_periodic_system(sc, Excitation("heave", 2.0, 2.0 * wn))
    np.testing.assert_allclose(lps.state_matrix, modes(sc).state_matrix, rtol=1e-12, atol=1e-12)
    inst = sc.instrument
    expected = -inst.pendulosity * 2.0 * math.cos(lps.rest[1]) / inst.equatorial_inertia
    assert lps.sin[0][3, 1] == pytest.approx(expected, rel=1e-12)
    others = np.abs(lps.sin[0]).copy()
    others[3, 1] = 0.0
    assert np.max(others) < 1e-12 and np.max(np.abs(lps.cos)) < 1e-12
    assert np.max(np.abs(lps.sin[1:])) < 1e-12


def _small_chart(**kw: Any) -> Any:
    sc = example.paper_scenario()
    wn = modes(sc).nutation_angular_frequency
    freqs = 2.0 * wn + np.linspace(-6e-4, 6e-4, 5)
    return stability_chart(sc, "heave", freqs, [0.0, 5.0, 10.0], workers=1, **kw)


def test_chart_tongue_is_labelled_principal() -> None:
    chart = _small_chart()
    assert chart.complete and chart.computed == 15
    assert np.all(chart.verdicts[0] == STABLE)  # no excitation: the quiet base is stable
    assert chart.verdicts[2, 2] == UNSTABLE
    (region,) = chart.region_info
    assert region.resonance is not None and region.resonance.label == "2wn/1"


def test_interrupted_chart_resumes_to_the_same_result(tmp_path: Any) -> None:
    path = tmp_path / "chart.npz"
    seen = []

    def stop(done: int, total: int) -> None:
        seen.append(done)
        if len(seen) == 1:
            raise KeyboardInterrupt

    partial = _small_chart(checkpoint=path, progress=stop)
    assert not partial.complete and path.exists()
    assert 0 < partial.computed < 15 and np.any(partial.verdicts == NOT_COMPUTED)
    resumed = _small_chart(checkpoint=path)
    straight = _small_chart()
    assert resumed.complete and resumed.resumed == partial.computed
    np.testing.assert_array_equal(resumed.verdicts, straight.verdicts)
    np.testing.assert_array_equal(resumed.multipliers, straight.multipliers)


@pytest.mark.parametrize(
    ("call", "fragment"),
    [
        (lambda: chart_grid(2.0, 1.0, 5, "frequency"), "must increase"),
        (lambda: chart_grid(1.0, 2.0, 0, "frequency"), "positive integer; got 0"),
        (lambda: chart_grid(1.0, 2.0, -3, "amplitude"), "positive integer; got -3"),
        (
            lambda: stability_chart(example.paper_scenario(), "heave", [2.0, 1.0], [1.0]),
            "frequencies must increase",
        ),
        (
            lambda: stability_chart(example.paper_scenario(), "twist", [1.0], [1.0]),
            "axis must be one of",
        ),
        (
            lambda: stability_chart(example.paper_scenario(), "heave", [1.0], [-1.0]),
            "must not be negative",
        ),
        (lambda: Excitation("roll", 2.0, 10.0), "< 90 deg"),
        (lambda: Excitation("heave", 1.0, -10.0), "angular_frequency must be positive"),
    ],
)
def test_bad_inputs_one_line(call: Any, fragment: str) -> None:
    with pytest.raises(InputError, match=fragment) as err:
        call()
    assert "\n" not in str(err.value)


def test_lab_base_stability() -> None:
    # A vibration table: no Earth rate, no speed.  The azimuth is neutral (a double
    # multiplier at 1, handled by the least-squares shooting and the margin), the
    # nutation tongue is there as on the ship.
    sc = example.paper_scenario()
    lab = replace(
        sc,
        earth=replace(sc.earth, rate=0.0),
        base=replace(sc.base, speed=0.0, acceleration=(0.0, 0.0, 0.0)),
    )
    lps = linear_periodic_system(lab, Excitation("heave", 1.0, 1000.0))
    wn = float(np.max(np.abs(np.linalg.eigvals(lps.state_matrix).imag)))
    inst = lab.instrument
    assert wn == pytest.approx(inst.angular_momentum / inst.equatorial_inertia, rel=1e-3)
    assert floquet(lab, Excitation("heave", 5.0, 1.37 * wn)).stable
    tongue = floquet(lab, Excitation("heave", 5.0, 2.0 * wn))
    assert not tongue.stable and tongue.converged


@pytest.mark.slow
def test_slow_excitation_of_the_north_seeking_mode() -> None:
    # Heave modulates the pendulous moment m l (g + a): at nu = 2 ws the north-seeking
    # mode is excited parametrically.  One period is 4.7 h, 1e7 nutation periods: the
    # scaled-inertia analysis makes it affordable, and two scalings six times apart must
    # agree within the errors they state.
    sc = example.paper_scenario()
    ws = modes(sc).slow_angular_frequency
    ex = Excitation("heave", 1.0, 2.0 * ws)
    tongue = slow_floquet(sc, ex, method="scaled")
    finer = slow_floquet(sc, ex, method="scaled", separation=3000.0)
    assert tongue.verdict == "unstable" and tongue.inertia_scale > 5e3
    assert abs(tongue.largest_exponent - finer.largest_exponent) < tongue.exponent_error
    assert tongue.exponent_error < 0.01 * tongue.largest_exponent
    # Without the periodic motion at any of the three scales there is nothing to
    # extrapolate from.
    assert tongue.converged
    failed = replace(tongue, quadrupled=replace(tongue.quadrupled, converged=False))
    assert failed.verdict == "no periodic motion"
    assert slow_floquet(sc, Excitation("heave", 1.0, 3.0 * ws), method="scaled").verdict == "stable"
    with pytest.raises(InputError, match="is not slow"):
        slow_floquet(sc, Excitation("heave", 1.0, 1000.0))


@pytest.mark.slow
def test_slow_analysis_equals_the_direct_one() -> None:
    # A fast turntable (rate 0.1 rad/s) and a 3000 rpm rotor: ws = 0.096 rad/s, so one
    # period at 2 ws (33 s, 18 000 Taylor steps) can be integrated directly.  The scaled
    # analysis (J_e x 5.7, 11.5, 22.9) must give the same exponent within its stated
    # error.  Measured: 2.1e-12 apart (7.4e-9 of the exponent 2.9047e-4 1/s), stated error
    # 4.9e-10; the linear extrapolation from J_e x 2.9 and 5.7 was 8.8e-11 apart and
    # stated 1.8e-9.  So the bound holds with room, and the error stays far below 1e-5.
    sc = _fast_top()
    sc = replace(sc, earth=replace(sc.earth, rate=0.1))
    lps = linear_periodic_system(sc, Excitation("heave", 1.0, 1.0))
    ws = float(np.min(np.abs(np.linalg.eigvals(lps.state_matrix).imag)))
    ex = Excitation("heave", 1.0, 2.0 * ws)
    reduced = slow_floquet(sc, ex, method="scaled")
    direct = floquet(sc, ex)
    assert not direct.stable and reduced.verdict == "unstable"
    assert abs(reduced.largest_exponent - direct.largest_exponent) < reduced.exponent_error
    assert reduced.exponent_error < 1e-5 * direct.largest_exponent


@pytest.mark.slow
def test_the_quadratic_extrapolation_converges_faster_than_the_linear_one() -> None:
    # The principal slow tongue of the paper's example (heave 1 m/s^2, at its predicted
    # centre): lambda(s) on the inertia scale s has a quadratic term, so the linear
    # extrapolation from s1, 2 s1 errs like s1^2.  Measured (1/s): the quadratic one at
    # separations 1000, 500, 250 gives 6.78148e-6 +- 9.2e-9, 6.77998e-6 +- 3.8e-8,
    # 6.74850e-6 +- 1.8e-7; the linear one at 500 gives 6.81816e-6 +- 1.1e-7.  Each
    # coarser separation's stated error must cover its distance from the finer one (the
    # finer is nearer the limit), the quadratic's stated error must be well under the
    # linear one's (ratio 2.9 measured, 2 asserted), and the linear extrapolant must lie
    # much farther from the finest value than the quadratic one does (25 times measured,
    # 10 asserted).
    sc = example.paper_scenario()
    t = vibration_analysis(sc, "heave").resonance("principal 2ω[slow]").tongue(1.0)
    assert t is not None
    ex = Excitation("heave", 1.0, t.centre)
    fine = slow_floquet(sc, ex, method="scaled", separation=1000.0)
    default = slow_floquet(sc, ex, method="scaled")
    coarse = slow_floquet(sc, ex, method="scaled", separation=250.0)
    assert default.inertia_scale == pytest.approx(2.0 * fine.inertia_scale)
    assert abs(coarse.largest_exponent - default.largest_exponent) < coarse.exponent_error
    assert abs(default.largest_exponent - fine.largest_exponent) < default.exponent_error
    k = default.inertia_scale
    lam_k, lam_2k = default.scaled.largest_exponent, default.doubled.largest_exponent
    linear = lam_k - (lam_2k - lam_k) * (k - 1.0) / k
    assert default.exponent_error < 0.5 * abs(lam_2k - lam_k)
    quadratic_miss = abs(default.largest_exponent - fine.largest_exponent)
    assert abs(linear - fine.largest_exponent) > 10.0 * quadratic_miss


@pytest.mark.slow
def test_slow_chart() -> None:
    sc = example.paper_scenario()
    ws = modes(sc).slow_angular_frequency
    chart = stability_chart(sc, "heave", [2.0 * ws, 3.0 * ws], [1.0], workers=1, slow=True)
    assert chart.verdicts.tolist() == [[UNSTABLE, STABLE]]
    assert chart.region_info[0].resonance is not None
    assert chart.region_info[0].resonance.label == "2ws/1"
    with pytest.raises(InputError, match="slow charts need every frequency"):
        stability_chart(sc, "heave", [1000.0], [1.0], slow=True)


def test_principal_tongue_width_is_four_growth_rates() -> None:
    # For a principal parametric resonance, first-order averaging gives the half-width
    # |nu - 2 wn| < 2 lambda_max: the tongue's edges (bisection to 1e-7 rad/s) against
    # the largest exponent at its centre, at 10 m/s^2 (the figure of docs/stability.md:
    # edges 7296.60274 and 7296.60380 rad/s).
    sc = example.paper_scenario()
    nu = 2.0 * modes(sc).nutation_angular_frequency
    chart = stability_chart(
        sc, "heave", nu + np.array([-8e-4, 0.0, 8e-4]), [10.0], workers=1, refine=1e-7
    )
    low, high = sorted(b.frequency for b in chart.boundaries)
    lam = float(chart.largest_exponent[0, 1])
    assert abs((high - low) / (4.0 * lam) - 1.0) < 0.02
    assert low == pytest.approx(7296.60274, abs=1e-5) and high == pytest.approx(
        7296.60380, abs=1e-5
    )


def test_floquet_cost_against_the_analysis() -> None:
    # The estimate counts FLOWS integrations of the period at STEPS_PER_PERIOD steps per
    # period of the fastest motion; the analysis at the paper's principal nutation
    # tongue takes its own steps per integration: within a factor 2 of the estimate's
    # share (the steps per period depend on the tolerance and the motion).
    sc = example.paper_scenario()
    ex = Excitation("heave", 5.0, 2.0 * modes(sc).nutation_angular_frequency)
    cost = floquet_cost(sc, ex)
    res = floquet(sc, ex)
    # At 2 w_n the excitation is the fastest motion.
    assert cost.fastest.what == "harmonic" and cost.period == pytest.approx(ex.period)
    assert cost.fastest.rate == pytest.approx(ex.angular_frequency)
    assert 0.5 < (cost.steps / FLOWS) / res.steps < 2.0
    # The scaled-inertia analysis: the scaled nutation, slower by the inertia scale.
    ws = modes(sc).slow_angular_frequency
    slow = floquet_cost(sc, Excitation("heave", 1.0, 2.0 * ws), slow=True, slow_method="scaled")
    reduced = slow_floquet(sc, Excitation("heave", 1.0, 2.0 * ws), method="scaled")
    assert slow.fastest.what == "nutation of the scaled instrument"
    assert slow.fastest.rate == pytest.approx(
        modes(sc).nutation_angular_frequency / reduced.inertia_scale, rel=1e-3
    )

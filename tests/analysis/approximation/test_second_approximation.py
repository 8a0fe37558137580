"""The second approximation (eqs. 22–24) and the averaged drift, against symbolic
identities, a second integration route and the exact solution."""

from __future__ import annotations

import math
from dataclasses import replace
from functools import cache

import numpy as np
import pytest
import scipy.integrate as si
import sympy as sp

from gyrocompass import simulate
from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import averager
from gyrocompass.analysis.approximation import averaging as av
from gyrocompass.analysis.approximation import drift as dr
from gyrocompass.analysis.approximation import printed_numbers as pf
from gyrocompass.analysis.approximation.symbolic import expansion as sx
from gyrocompass.analysis.approximation.symbolic import printed_expressions as pe
from gyrocompass.equations import derivation as dv
from gyrocompass.model import BaseMotion, InitialState, Scenario
from gyrocompass.paper.example import paper_scenario

WINDOW = 0.5  # s: ~290 nutation periods, 1e-4 of the north-seeking period


def paper(alpha: float = 0.0, beta: float = 0.0, ad: float = 0.0, bd: float = 0.0) -> Scenario:
    return paper_scenario(InitialState(alpha, beta, ad, bd))


def moving(alpha: float, beta: float, ad: float, bd: float) -> Scenario:
    base = BaseMotion(
        latitude=math.radians(45.0),
        speed=15.0,
        course=math.radians(100.0),
        acceleration=(0.5, -0.3, 0.2),
        coriolis=False,
    )
    return replace(paper(), base=base, initial=InitialState(alpha, beta, ad, bd))


# --- symbolic -----------------------------------------------------------------------


def test_second_approximation_rhs_is_minus_half_the_hessian() -> None:
    # Route 2: the second-order Taylor terms of the exact residuals at rest,
    # 1/2 y^T (d^2 r / dy^2) y, against the series expansion's N2 (rhs = -N2).
    sec = sx.second_approximation_expressions()
    res = sx.steady_residuals()
    variables = [dv.alpha, dv.beta, dv.alpha_dot, dv.beta_dot, dv.alpha_ddot, dv.beta_ddot]
    point = {
        dv.alpha: sx.alpha_0,
        dv.beta: sx.beta_0,
        dv.alpha_dot: 0,
        dv.beta_dot: 0,
        dv.alpha_ddot: 0,
        dv.beta_ddot: 0,
    }
    y = sp.Matrix(sx.SMALL)
    for i in range(2):
        hess = sp.hessian(res[i], variables).subs(point)
        quad = sp.expand((y.T * hess * y)[0] / 2)
        assert sp.simplify(sp.expand_trig(quad + sec.rhs[i])) == 0
    # The operator of (22)-(23) is that of (15): (24) is (16).
    assert sec.characteristic == sx.first_approximation_expressions().characteristic


def test_free_gyroscope_has_no_averaged_drift() -> None:
    # No base rotation, no pendulum: the angular momentum is fixed in space and the spin
    # axis cones about it, so the mean drift of the averaged second approximation must
    # vanish identically -- the large J_e terms of the paper's formula cancel.
    e = sx.averaged_drift_expressions()
    free = {dv.w0x: 0, dv.w0y: 0, dv.w0z: 0, dv.ml: 0, sx.h: dv.H * sp.cos(sx.beta_0)}
    assert sp.simplify(e.alpha_rate.subs(free)) == 0
    assert sp.simplify(e.beta_rate.subs(free)) == 0


def test_symbolic_means_reproduce_the_papers_means_at_beta0_zero() -> None:
    # Purpose: which of the paper's printed means over the nutation are reproduced (at
    # beta0 = 0, h = H, where its (21) holds).  All but one: the printed
    # <alpha1_ddot beta1_dot> = 0 is -(H/2Je)(a0dot^2 + b0dot^2) (the gyroscopic
    # J_e alpha1_ddot ~ -H beta1_dot makes it -H/J_e <beta1_dot^2>).  The expansion of
    # J_e alpha_ddot cos^2(beta) produces alpha1_ddot beta1, not alpha1_ddot beta1_dot
    # (which is not a torque), and <alpha1_ddot beta1> = 0 does hold.
    m = sx.mean_product_expressions()
    at0 = {sx.beta_0: 0, sx.h: dv.H}
    wrong = {"alpha_1_ddot*beta_1_dot"}
    for key, printed in pe.MEANS.items():
        x, y = key.split("*")
        diff = sp.simplify(m.mean(x, y).subs(at0) - printed)
        assert (diff == 0) is (key not in wrong), key
    rho2 = sx.alpha_rate_0**2 + sx.beta_rate_0**2
    assert (
        sp.simplify(m.mean("alpha_1_ddot", "beta_1_dot").subs(at0) + dv.H / (2 * dv.Je) * rho2) == 0
    )
    assert sp.simplify(m.mean("alpha_1_ddot", "beta_1").subs(at0)) == 0


def test_numeric_means_agree_with_the_symbolic_ones() -> None:
    # The numeric means come from the full linear first approximation (stiffness kept);
    # the symbolic ones from the spun-up nutation.  They differ at relative order
    # K/(h w0) ~ 3e-7 (more where a mean is itself small: compare on the scale of the
    # largest of its row and column).
    s = paper(0.1, 0.25, 0.7, -0.4)
    fa = ap.first_approximation(s)
    d = av.averaged_drift(s, corrected=False)
    sym = sx.mean_product_expressions().matrix
    vals = dict(zip(sx.PARAMETERS, fa.conditions.values(), strict=True))
    vals.update({sx.alpha_rate_0: 0.7, sx.beta_rate_0: -0.4, sx.h: fa.linearisation.velocity[0, 1]})
    num = d.means.matrix
    f = sp.lambdify(list(vals), sym.tolist(), modules="math")
    sm = np.array(f(*vals.values()), dtype=float)
    diag = np.sqrt(np.abs(np.diag(num)))
    for i in range(6):
        for j in range(6):
            assert abs(num[i, j] - sm[i, j]) <= 1e-5 * diag[i] * diag[j]


# --- (24) --------------------------------------------------------------------------


def test_printed_24_and_its_roots() -> None:
    # Purpose: the paper's claim that (24) is 14e-8 l^4 + 1.88 l^2 - 2e-4 l + 2e-8 = 0
    # with roots +-677i, +-3600i.  A real quartic with a non-zero odd coefficient cannot
    # have four imaginary roots; the printed polynomial's roots are a growing and a
    # decaying pair, not +-677i; and a quartic with roots +-677i, +-3600i and leading
    # coefficient 14e-8 has constant term 8.3e5, not 2e-8.
    roots = pf.printed_roots(pf.PRINTED_POLYNOMIAL_24).roots
    assert all(abs(z.real) > 1e-6 for z in roots)
    assert not any(abs(abs(z.imag) - 677.0) < 1.0 for z in roots)
    quartic = np.poly1d([1.0, 0.0, 677.0**2]) * np.poly1d([1.0, 0.0, 3600.0**2]) * 14e-8
    assert quartic.coeffs[2] == pytest.approx(1.88, rel=0.01)
    assert quartic.coeffs[4] == pytest.approx(8.3e5, rel=0.01)
    # Derived, (24) is (16): its roots for the example are the nutation and the slow
    # north-seeking pair, both on the imaginary axis.
    sa = av.second_approximation(paper())
    assert sa.characteristic.roots == ap.first_approximation(paper()).characteristic.roots
    assert set(sa.characteristic.kinds) == {"imaginary"}


def test_combination_frequencies() -> None:
    sa = av.second_approximation(paper())
    wn = sa.characteristic.nutation_frequency
    ws = abs(sa.characteristic.slow_roots[0].imag)
    freqs = sorted(round(f.angular_frequency, 6) for f in sa.combination_frequencies)
    expected = sorted(
        round(x, 6)
        for x in (0.0, 0.0, 2 * ws, 2 * ws, wn - ws, wn - ws, wn + ws, wn + ws, 2 * wn, 2 * wn)
    )
    assert freqs == pytest.approx(expected, abs=1e-9 * wn)


# --- the second approximation as a solution ----------------------------------------


def test_second_approximation_solution_against_direct_integration() -> None:
    # Route 2: integrate x1' = A x1, x2' = A x2 + B f(y1) with SciPy's DOP853 and compare
    # with the matrix-exponential propagation of evaluate().  The coefficients move with
    # the precession: here they are interpolated between the linearisations at both ends
    # of the span (evaluate() uses their derivative and the first order in it).
    s = paper(0.0, 0.3, 1.0, 0.5)
    sa = av.second_approximation(s, corrected=True)
    period = 2 * math.pi / sa.first.nutation_frequency
    t = np.linspace(0.0, 30 * period, 601)
    cond, ref = sa.first.conditions, sa.first.linearisation.reference_rates

    def parts(tt: float) -> tuple[np.ndarray, ...]:
        c = replace(cond, alpha=cond.alpha + ref[0] * tt, beta=cond.beta + ref[1] * tt)
        lin = ap.Linearisation.at(c, ref)
        return lin.state_matrix, lin.acceleration_rows(), np.linalg.inv(lin.mass), lin.hessians

    start, end = parts(0.0), parts(t[-1])

    def rhs(tt: float, z: np.ndarray) -> np.ndarray:
        w = tt / t[-1]
        a_mat, e, minv, hess = ((1 - w) * x + w * y for x, y in zip(start, end, strict=True))
        y = e @ z[:4]
        f = np.array([-0.5 * y @ hess[i] @ y for i in range(2)])
        d2 = a_mat @ z[4:]
        d2[2:] += minv @ f
        return np.concatenate([a_mat @ z[:4], d2])

    sol = si.solve_ivp(
        rhs,
        (0.0, t[-1]),
        np.concatenate([sa.first.initial_state, np.zeros(4)]),
        t_eval=t,
        method="DOP853",
        rtol=1e-12,
        atol=1e-20,
    )
    q2 = sa.evaluate(t).states() - sa.first.evaluate(t).states()
    scale = np.max(np.abs(sol.y[4:6]))
    # DOP853 at rtol 1e-12 over 30 periods: ~1e-10 relative.
    assert np.max(np.abs(q2[:, :2] - sol.y[4:6].T)) <= 1e-8 * scale


@cache
def _run(s: Scenario, duration: float, step: float) -> tuple[np.ndarray, np.ndarray]:
    tr = simulate(s, duration=duration, output_step=step, tolerance=1e-16)
    return tr.t, tr.states()[:, :2]


def test_second_approximation_error_is_third_order() -> None:
    # Errors with the zero-rate run's subtracted (see the first-approximation test).
    # A term linear in the rates and the precession (the frozen reference) sets a floor
    # near 1e-10 * rate rad over 40 periods; the rates are taken above it.
    period = 2 * math.pi / 3648.3

    def err(eps: float) -> np.ndarray:
        s = paper(0.0, 0.3, eps, 0.6 * eps)
        t, exact = _run(s, 40 * period, period / 32)
        return exact - av.second_approximation(s, corrected=True).evaluate(t).states()[:, :2]

    base = err(0.0)
    errs = [np.max(np.abs(err(eps) - base)) for eps in (1.6, 0.8, 0.4)]
    for i in range(2):
        assert math.log2(errs[i] / errs[i + 1]) == pytest.approx(3.0, abs=0.25)


# --- averaged drift against the exact solution -------------------------------------

CASES = {
    "paper, beta0 = 0, alpha rate": paper(0.0, 0.0, 1.0, 0.0),
    "paper, beta0 = 0, beta rate": paper(0.0, 0.0, 0.0, 1.0),
    "paper, beta0 = 0.3": paper(0.0, 0.3, 1.0, 0.5),
    "moving base, beta0 = 0.1": moving(0.4, 0.1, 0.7, -0.6),
    "moving base, beta0 = -0.2": moving(0.0, -0.2, -0.5, 0.8),
}


@cache
def _measured(name: str) -> tuple[dr.DriftMeasurement, dr.DriftMeasurement, av.AveragedDrift]:
    s = CASES[name]
    exact = dr.exact_drift(s, duration=WINDOW)
    second = dr.approximate_drift(s, duration=WINDOW, output_step=exact.output_step, corrected=True)
    return exact, second, av.averaged_drift(s)


@cache
def _half_window(name: str) -> dr.DriftMeasurement:
    full = _measured(name)[0]
    return dr.exact_drift(CASES[name], duration=WINDOW / 2, output_step=full.output_step)


# Relative accuracy of the second approximation seen on these cases: 4e-4 for alpha and
# 1.2e-3 for beta, all within 0.5 sigma of the measurement.  For beta at beta0 != 0 this
# needs the coefficients moving with the precession (G(t) = G0 + G1 t in
# SecondApproximation.evaluate and the averaged drift): with them frozen at the start the
# beta drift is off by 1.1% here (3.6% at beta0 = 0.5), a term of the same order (G1 is of
# the order of the torque) that does not grow with the window.
REL = {"alpha": 1e-3, "beta": 1e-3}


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("q", ["alpha", "beta"])
def test_averaged_drift_against_the_exact_solution(name: str, q: str) -> None:
    exact, second, avg = _measured(name)
    ex = getattr(exact, f"{q}_even")
    sec = getattr(second, f"{q}_even").slope
    pred = getattr(avg, f"{q}_rate")
    # The second approximation over the same window: 4 sigma of the measurement plus
    # its relative accuracy.
    tol = 4 * ex.uncertainty + REL[q] * abs(ex.slope)
    assert abs(sec - ex.slope) <= tol
    # The averaged rate is the rate at t = 0; within the window the mean forcing changes
    # with the drifting nutation centre.  A rate changing linearly within the window T
    # has the slope r(T/2): two windows give r(0) = 2 slope(T/2) - slope(T), with the
    # uncertainties of both (the extrapolation doubles the short window's).
    half = getattr(_half_window(name), f"{q}_even")
    start = 2.0 * half.slope - ex.slope
    sigma = math.hypot(2.0 * half.uncertainty, ex.uncertainty)
    assert abs(pred - start) <= 4 * sigma + REL[q] * abs(start)
    # Linear in the rates: the odd part is the first approximation's (window slope).
    odd = getattr(exact, f"{q}_odd")
    first = getattr(second, f"{q}_odd").slope
    assert abs(first - odd.slope) <= 4 * odd.uncertainty + 3e-4 * abs(odd.slope)


def test_papers_rule_alone_is_not_the_second_order_drift() -> None:
    # Dividing the constant part of the right-hand sides by the velocity coefficient
    # (the paper's rule) leaves out the stiffness acting on the second-order shift of the
    # nutation centre; where the large terms cancel (beta0 != 0) it is of the same order.
    exact, _, avg = _measured("paper, beta0 = 0.3")
    ex = exact.alpha_even
    assert abs(avg.alpha_rate_balance - ex.slope) > 0.3 * abs(ex.slope)
    assert abs(avg.alpha_rate - ex.slope) < 1e-3 * abs(ex.slope) + 4 * ex.uncertainty
    # Expanding about rest (leaving out the precession) is off by 7% even at beta0 = 0.
    exact0, _, _ = _measured("paper, beta0 = 0, alpha rate")
    rest = av.averaged_drift(CASES["paper, beta0 = 0, alpha rate"], corrected=False)
    assert abs(rest.alpha_rate - exact0.alpha_even.slope) > 0.05 * abs(exact0.alpha_even.slope)


def test_even_part_scales_with_the_square_of_the_rates() -> None:
    s = CASES["paper, beta0 = 0.3"]
    small = replace(s, initial=replace(s.initial, alpha_rate=0.5, beta_rate=0.25))
    big = _measured("paper, beta0 = 0.3")[0]
    half = dr.exact_drift(small, duration=WINDOW, output_step=big.output_step)
    for q in ("alpha", "beta"):
        x, y = getattr(big, f"{q}_even"), getattr(half, f"{q}_even")
        # 4 sigma of the ratio; the quartic terms are (amplitude)^2 ~ 1e-7 relative.
        sigma = 4 * math.hypot(x.uncertainty / x.slope, 4 * y.uncertainty / (4 * y.slope))
        assert x.slope / y.slope == pytest.approx(4.0, rel=sigma)


def test_papers_printed_drift_is_not_reproduced() -> None:
    # Purpose: the printed numerical <alpha2_dot> at beta0 = 0,
    # [-2.6 (3 a0dot^2 + b0dot^2) + 0.8 (...)(a0x sin a0 - a0y cos a0)] 1e-11, against the
    # exact even part of the drift.
    s = CASES["paper, beta0 = 0, alpha rate"]
    vals = pe.values(s)
    printed = float(pe.PRINTED_DRIFT_ALPHA_0.subs(vals))
    exact = _measured("paper, beta0 = 0, alpha rate")[0].alpha_even.slope
    assert printed / exact == pytest.approx(8.7, rel=0.05)  # not reproduced: 8.7 times


def test_coefficients_moving_with_the_precession_close_the_beta_gap() -> None:
    # With the coefficients frozen at the start the beta drift at beta0 = 0.3 is off by
    # 1.1% (8 sigma); the term of the moving coefficients (quadrature on a contour)
    # makes up the difference, and the same quadrature without it is the closed form.
    s = CASES["paper, beta0 = 0.3"]
    exact, _, avg = _measured("paper, beta0 = 0.3")
    fa = ap.first_approximation(s, corrected=True)
    nu = np.array([0.0, 0.0, 1.0, 0.5])
    frozen = averager.Averager(fa.linearisation).second_order(nu).rate
    moving = averager.Averager(fa.linearisation, averager.generator_rate(fa)).moving_rate(nu)
    ex = exact.beta_even
    assert abs(frozen[1] - ex.slope) > 0.008 * abs(ex.slope)
    assert avg.beta_rate == pytest.approx(frozen[1] + moving[1], rel=1e-12)
    assert abs(avg.beta_rate - ex.slope) <= 4 * ex.uncertainty + 1e-3 * abs(ex.slope)
    assert abs(moving[0]) < 1e-6 * abs(avg.alpha_rate)  # alpha: negligible


def test_printed_left_sides_of_22_23_are_not_the_operator_of_16() -> None:
    # The operator of (22)-(23) is that of (15) (derived).  The printed left sides, with
    # the derived A1 ... B3 put in, differ from it by terms of their own: an extra
    # 2 Je b k sin(2 alpha0) cos^2(beta0) alpha2 in (22); Je c in place of A2 =
    # Je (2 c cos^2 beta0 + a sin 2 beta0) in (23); B2 replaced by its H d and Je a d
    # terms; and -A3 (= -B2, derived) by -m l (a0x cos alpha0 - a0y sin alpha0) cos beta0.
    s = paper(0.4, 0.3)
    fa = ap.first_approximation(s)
    lin = fa.linearisation
    vals = pe.values(s)
    vals.update({getattr(pe, f"{n}s"): getattr(fa.coefficients, n) for n in ap.COEFFICIENT_NAMES})
    groups = ((pe.aldd2, pe.bedd2), (pe.ald2, pe.bed2), (pe.al2, pe.be2))
    printed = [
        np.array([[float(sp.diff(lhs, v).subs(vals)) for v in g] for lhs in pe.LHS_22_23])
        for g in groups
    ]
    derived = [lin.mass, lin.velocity, lin.stiffness]
    sh, cond, b2 = fa.shorthand, fa.conditions, fa.coefficients.B2
    je, h, ml, (b0, a0) = cond.je, cond.h, cond.ml, (cond.beta, cond.alpha)
    ax, ay = cond.acceleration[:2]
    k01 = -(h * math.sin(b0) + je * sh.a * math.cos(2 * b0)) * sh.d + b2
    expected = [
        np.zeros((2, 2)),
        np.array([[0.0, 0.0], [-je * (sh.c * math.cos(2 * b0) + sh.a * math.sin(2 * b0)), 0.0]]),
        np.array(
            [
                [2 * je * sh.b * sh.k * math.sin(2 * a0) * math.cos(b0) ** 2, k01],
                [-ml * (ax * math.cos(a0) - ay * math.sin(a0)) * math.cos(b0) + b2, 0.0],
            ]
        ),
    ]
    for p, d, e in zip(printed, derived, expected, strict=True):
        # Rounding of the evaluation: 1e-12 of the largest coefficient.
        assert np.max(np.abs((p - d) - e)) <= 1e-12 * np.max(np.abs(d))
    # None of the differences is rounding (1e-16 of the coefficient): each is above 1e-10.
    assert abs(expected[1][1, 0]) > 1e-10 * abs(derived[1][1, 0])
    assert abs(expected[2][0, 0]) > 1e-10 * abs(derived[2][0, 0])
    assert abs(expected[2][0, 1]) > 1e-10 * abs(b2)
    assert abs(expected[2][1, 0]) > 1e-10 * abs(derived[2][1, 0])


@pytest.mark.parametrize("beta0", [0.0, 0.3])
def test_nutation_roots_of_24_are_the_frequency_of_the_exact_run(beta0: float) -> None:
    # The nutation pair of (24) (the operator of (15), about the precession) against the
    # frequency of an exact run fitted over 60 periods: they agree to 2e-10 relative (the
    # amplitude of the nutation shifts its frequency at second order, ~1e-11 here, and
    # the slow terms bias the fit less than that); 1e-9 leaves a margin.
    from gyrocompass.analysis.marine.signal import fit_sine

    s = paper(0.0, beta0, 0.01, 0.005)
    w = av.second_approximation(s, corrected=True).characteristic.nutation_frequency
    period = 2 * math.pi / w
    tr = simulate(s, duration=60 * period, output_step=period / 32, tolerance=1e-16)
    for x in (tr.alpha, tr.beta):
        assert fit_sine(tr.t, x).angular_frequency == pytest.approx(w, rel=1e-9)


def test_papers_rule_for_beta_at_beta0_0_is_a_result_not_rounding() -> None:
    # At beta0 = 0 the rule's large terms cancel to H - h = B1 = 2 Je c (2e-8 of H): the
    # tiny <beta2_dot> (~1e-25 rad/s here) is the rule's value, as 30-digit evaluation of
    # the symbolic expression shows; double precision holds it to 1e-6.
    s = CASES["paper, beta0 = 0, alpha rate"]
    avg = av.averaged_drift(s)
    fa = ap.first_approximation(s)
    e = sx.averaged_drift_expressions()
    vals = dict(zip(sx.PARAMETERS, fa.conditions.values(), strict=True))
    vals.update({sx.alpha_rate_0: 1.0, sx.beta_rate_0: 0.0, sx.h: fa.linearisation.velocity[0, 1]})
    exact = float(sp.N(e.beta_rate.subs(vals), 30))
    assert exact != 0.0 and abs(exact) < 1e-6 * abs(avg.alpha_rate_paper_rule)
    assert avg.beta_rate_paper_rule == pytest.approx(exact, rel=1e-6)

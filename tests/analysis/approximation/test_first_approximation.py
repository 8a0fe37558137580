"""The first approximation (eqs. 12–21): symbolic identities, roots, closed form, and the
exact solution as the judge."""

from __future__ import annotations

import math
from dataclasses import replace
from functools import cache

import numpy as np
import pytest
import sympy as sp

from gyrocompass import simulate
from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import printed_numbers as pf
from gyrocompass.analysis.approximation.drift import fit_drift
from gyrocompass.analysis.approximation.symbolic import expansion as sx
from gyrocompass.analysis.approximation.symbolic import printed_expressions as pe
from gyrocompass.equations import derivation as dv
from gyrocompass.model import BaseMotion, Gyrocompass, InitialState, InputError, Rotor, Scenario
from gyrocompass.paper.example import paper_scenario


def paper(alpha: float = 0.0, beta: float = 0.0, ad: float = 0.0, bd: float = 0.0) -> Scenario:
    return paper_scenario(InitialState(alpha, beta, ad, bd))


def other_scenarios() -> list[Scenario]:
    """Cases unlike the paper's: another voyage and acceleration, a tilted start, a rotor
    spinning the other way."""
    base = BaseMotion(
        latitude=math.radians(-35.0),
        speed=12.0,
        course=math.radians(200.0),
        acceleration=(-0.4, 0.7, 0.3),
        coriolis=False,
    )
    rotor = Rotor.cylinder(radius=0.05, height=0.03, spin_rate=-1500.0, mass=1.2)
    s = replace(paper(), base=base, initial=InitialState(0.6, -0.25, 0.3, -0.2))
    return [
        paper(),
        paper(0.2, 0.3, 0.5, 0.1),
        s,
        replace(s, instrument=Gyrocompass(rotor, offset=3e-4)),
    ]


# --- symbolic -----------------------------------------------------------------------


def test_two_routes_to_the_first_approximation_agree_exactly() -> None:
    # Route 1: the series expansion of expansion(); route 2: the Jacobian of the exact
    # residuals at the reference motion.  Equal as expressions, not just numerically.
    ex = sx.expansion()
    res = sx.steady_residuals()
    variables = [dv.alpha, dv.beta, dv.alpha_dot, dv.beta_dot, dv.alpha_ddot, dv.beta_ddot]
    point = {
        dv.alpha: sx.alpha_0,
        dv.beta: sx.beta_0,
        dv.alpha_dot: sx.alpha_rate_ref,
        dv.beta_dot: sx.beta_rate_ref,
        dv.alpha_ddot: 0,
        dv.beta_ddot: 0,
    }
    jac = res.jacobian(variables).subs(point)
    series = [ex.stiffness, ex.velocity, ex.mass]
    for i in range(2):
        for j in range(6):
            mat = series[j // 2]
            assert sp.simplify(mat[i, j % 2] - jac[i, j]) == 0, (i, j)
        assert sp.simplify(ex.zeroth[i] - res[i].subs(point)) == 0


def test_gyroscopic_matrix_is_skew_and_stiffness_symmetric_at_rest() -> None:
    # The structure that makes (16) biquadratic: C11 = C22 = 0, C21 = -C12, K21 = K12,
    # i.e. A2 = B1 and A3 = B2 identically (the paper prints them different).
    fe = sx.first_approximation_expressions()
    assert fe.diagonal_velocity == (0, 0)
    cf = fe.coefficients
    assert sp.simplify(cf["A2"] - cf["B1"]) == 0
    assert sp.simplify(cf["A3"] - cf["B2"]) == 0
    ex = sx.expansion().at_rest()
    assert sp.simplify(ex.velocity[0, 1] + ex.velocity[1, 0]) == 0


def test_derived_coefficients_in_the_papers_shorthand() -> None:
    # Independent of the expansion: the classical gyrocompass terms.  A1 carries the
    # directive term H c cos(beta0) that the printed A1 lacks; B3 carries +H(a sin + c cos),
    # the printed one has the opposite sign (the slip of the paper's eq. 11).
    fe = sx.first_approximation_expressions()
    a1 = sx.in_paper_notation(fe.coefficients["A1"])
    b3 = sx.in_paper_notation(fe.coefficients["B3"])
    b1 = sx.in_paper_notation(fe.coefficients["B1"])
    a, c, d, b0 = sx.a, sx.c, sx.d, sx.beta_0
    je, h = dv.Je, dv.H
    assert (
        sp.simplify(
            a1.subs({dv.ml: 0})
            - (
                h * c * sp.cos(b0)
                - je * a * c * sp.sin(2 * b0) / 2
                - je * (c**2 - d**2) * sp.cos(b0) ** 2
            )
        )
        == 0
    )
    assert sp.simplify(b3.coeff(h) - (a * sp.sin(b0) + c * sp.cos(b0))) == 0
    assert sp.simplify(b1 - je * (2 * c * sp.cos(b0) ** 2 + a * sp.sin(2 * b0))) == 0


# --- roots ------------------------------------------------------------------------


@pytest.mark.parametrize("index", range(4))
def test_roots_of_16_are_the_eigenvalues_of_the_state_matrix(index: int) -> None:
    s = other_scenarios()[index]
    fa = ap.first_approximation(s)
    eig = ap.quadratic_eigenvalues(
        fa.linearisation.mass, fa.linearisation.velocity, fa.linearisation.stiffness
    )
    scale = max(abs(z) for z in eig)
    # eig is backward stable: absolute error ~ eps*||A|| ~ 1e-16*omega0; the polished
    # polynomial roots and the closed form reach the small roots to relative rounding.
    for roots in (fa.characteristic.numeric_roots, fa.characteristic.closed_form_roots):
        assert roots is not None
        for z, e in zip(roots, eig, strict=True):
            assert abs(z - e) <= 1e-12 * scale + 1e-7 * abs(e)
    assert fa.characteristic.form == "biquadratic"
    # The derived equations are conservative: no real root h, no damping p (to the
    # roots' rounding, as above).
    assert abs(fa.characteristic.nutation_damping) <= 1e-12 * scale
    assert set(fa.characteristic.kinds) <= {"imaginary", "real"}


def test_spun_up_form_drops_terms_of_relative_order_je_omega_over_h() -> None:
    for s in other_scenarios():
        fa = ap.first_approximation(s)
        cond = fa.conditions
        w0 = max(abs(x) for x in cond.rates)
        # Relative order of what (17) drops: J_e*omega0/H and J_e*K/H^2 (K ~ ml g, H w0).
        small = cond.je * (w0 + cond.ml * cond.g / abs(cond.h)) / abs(cond.h)
        for z, y in zip(fa.characteristic.roots, fa.spun_up.roots, strict=True):
            assert abs(z - y) <= 20 * small * abs(z)
        # Its nutation root is exactly H/Je.
        assert fa.spun_up.nutation_frequency == pytest.approx(abs(cond.h) / cond.je, rel=1e-14)


def test_paper_17_discriminant_and_root_structure() -> None:
    # Purpose: check the paper's claims about (17).  The discriminant of its cubic is
    # -Je^2 H^4 cos^2(b0) (4 H^2 cos^2(b0) + 27 Je^2 d^2 sin^2(b0)): the printed cos^4 is a
    # slip.  Its roots are one real h ~ d tan(b0) and -h/2 +- i omega0, so h > 0 (and a
    # damped pair) only when d sin(b0) > 0.
    je, h, d, b0, lam = dv.Je, dv.H, sx.d, sx.beta_0, sx.lam
    cubic = sp.Poly(sp.cancel(pe.EQUATION_17 / lam), lam)
    disc = sp.discriminant(cubic, lam)
    expected = (
        -(je**2)
        * h**4
        * sp.cos(b0) ** 2
        * (4 * h**2 * sp.cos(b0) ** 2 + 27 * je**2 * d**2 * sp.sin(b0) ** 2)
    )
    assert sp.simplify(disc - expected) == 0
    assert sp.simplify(disc - pe.DISCRIMINANT_17) != 0
    s = paper(0.0, 0.3)
    pc = pf.printed_characteristics(s)
    sh = ap.first_approximation(s).shorthand
    real = [z for z, kind in zip(pc.spun_up.roots, pc.spun_up.kinds, strict=True) if kind == "real"]
    assert len(real) == 1
    # Leading order h = d tan(b0); the relative correction is (Je d / H)^2-small.
    assert real[0].real == pytest.approx(sh.d * math.tan(0.3), rel=1e-6)
    assert real[0].real < 0  # d < 0 on this course: the printed "h > 0" does not hold
    assert pc.spun_up.nutation_damping == pytest.approx(real[0].real / 2, rel=1e-6)


# --- solutions ----------------------------------------------------------------------


@cache
def _exact(s: Scenario, duration: float, step: float) -> np.ndarray:
    tr = simulate(s, duration=duration, output_step=step, tolerance=1e-16)
    return np.column_stack([tr.t, tr.states()])


def test_closed_form_21_against_the_general_solution() -> None:
    s = paper(0.0, 0.0, 0.01, -0.004)
    fa = ap.first_approximation(s)
    cf = ap.closed_form(s)
    period = 2 * math.pi / cf.omega
    t = np.linspace(0.0, 10 * period, 401)
    general = fa.evaluate(t).states()
    closed = cf.evaluate(t).states()
    amp = cf.A_alpha1
    # (21) neglects the stiffness: relative phase error ~ (K/(h w0)) w0 t ~ 3e-7 * 63 and a
    # centre drift (first_order_drift) * t; 1e-4 of the amplitude covers both.
    assert np.max(np.abs(general[:, :2] - closed[:, :2])) <= 1e-4 * amp
    assert np.max(np.abs(general[:, 2:] - closed[:, 2:])) <= 1e-4 * amp * cf.omega
    # Constants as derived: centre -(Je/h) b0dot, (Je/h) a0dot; the phase by atan2.
    je = fa.conditions.je
    assert cf.C_alpha0 == pytest.approx(-je / cf.gyroscopic * -0.004, rel=1e-14)
    assert cf.C_beta0 == pytest.approx(je / cf.gyroscopic * 0.01, rel=1e-14)
    assert cf.delta_alpha1 == pytest.approx(math.atan2(-0.004, 0.01), rel=1e-14)
    # The general solution's nutation centre is the closed form's to the same order.
    c = fa.centre_offset
    assert c[0] == pytest.approx(cf.C_alpha0, rel=1e-5)
    assert c[1] == pytest.approx(cf.C_beta0, rel=1e-5)


def test_printed_21_phase_is_wrong_for_negative_alpha_rate() -> None:
    # Purpose: show where the printed (21) fails.  With delta = arctan(b0dot/a0dot) the
    # initial condition alpha_1(0) = 0 holds for a0dot > 0 and fails for a0dot < 0.
    t = sp.Symbol("t")
    form = pe.closed_form_21(t)
    for ad, ok in ((0.01, True), (-0.01, False)):
        vals = {sx.alpha_rate_0: ad, sx.beta_rate_0: 0.004, t: 0}
        a0 = float(form["alpha_1"].subs(vals))
        rate0 = float(form["alpha_1_dot"].subs(vals))
        assert (abs(a0) < 1e-12 and abs(rate0 - ad) < 1e-12) is ok


def test_closed_form_and_general_solution_follow_the_exact_solution() -> None:
    s = paper(0.0, 0.0, 2e-3, 1e-3)
    cf = ap.closed_form(s)
    period = 2 * math.pi / cf.omega
    data = _exact(s, 20 * period, period / 32)
    t, exact = data[:, 0], data[:, 1:]
    corrected = ap.first_approximation(s, corrected=True).evaluate(t).states()
    # The corrected first approximation: the error is second order in the small
    # quantities (rates and precession), ~ (Je/H)^2 rates^2 ~ 1e-13 here; 1e-11 leaves
    # room for the secular growth over 20 periods.
    assert np.max(np.abs(corrected[:, :2] - exact[:, :2])) < 1e-11
    # The paper's homogeneous (15) and the closed form miss the precession: their error
    # is the precession itself, |q_r| t.
    fa = ap.first_approximation(s)
    drift = math.hypot(*fa.precession_rates) * t[-1]
    for approx in (fa.evaluate(t).states(), cf.evaluate(t).states()):
        err = np.max(np.hypot(*(approx[:, :2] - exact[:, :2]).T))
        assert err == pytest.approx(drift, rel=0.02)


def test_zeroth_order_torque_makes_the_axis_precess() -> None:
    # At alpha0 = beta0 = 0 the derived constant torques are Q_alpha = -H d and
    # Q_beta = H a - m l a0y (up to J_e terms, relative J_e w0 / H ~ 1e-8), and the
    # gyroscopic balance gives the precession alpha_dot = -a + m l a0y / H,
    # beta_dot = -d: an independent estimate.  The exact zero-rate run must drift at it.
    s = paper()
    fa = ap.first_approximation(s)
    cond, sh = fa.conditions, fa.shorthand
    ml_a0y = cond.ml * cond.acceleration[1]
    assert fa.constant_torque[0] == pytest.approx(-cond.h * sh.d, rel=1e-5)
    assert fa.constant_torque[1] == pytest.approx(cond.h * sh.a - ml_a0y, rel=1e-5)
    guess = (-sh.a + ml_a0y / cond.h, -sh.d)
    for x, y in zip(fa.precession_rates, guess, strict=True):
        assert x == pytest.approx(y, rel=1e-6)
    data = _exact(s, 0.05, 1e-4)
    t, exact = data[:, 0], data[:, 1:]
    for i in range(2):
        fit = fit_drift(t, exact[:, i], frequency=fa.nutation_frequency)
        # Within the window the precession itself changes (the stiffness acts on the
        # displaced axis): |C^-1 K q_r| T/2 ~ 1e-3 * q_r * 0.025, relative 2.5e-5.
        assert fit.slope == pytest.approx(fa.precession_rates[i], rel=1e-4)
    # The paper's printed sign of H a in (11) would give -H a - m l a0y and a precession
    # near +1.8e-4 rad/s; the exact run says 3.9e-5.
    assert abs(fa.precession_rates[0]) < 1e-4


def _error(eps: float, corrected: bool) -> tuple[np.ndarray, np.ndarray]:
    s = paper(0.0, 0.3, eps, 0.6 * eps)
    period = 2 * math.pi / 3648.3
    data = _exact(s, 40 * period, period / 32)
    t, exact = data[:, 0], data[:, 1:]
    approx = ap.first_approximation(s, corrected=corrected).evaluate(t).states()
    return t, exact[:, :2] - approx[:, :2]


def test_error_of_the_first_approximation_is_second_order_in_the_rates() -> None:
    # At beta0 = 0.3 (at beta0 = 0 the quadratic terms vanish by symmetry and the error is
    # third order).  The error of the run from the same angles with zero rates (the
    # reference precession's own, second order in the torque) is subtracted: what is left
    # is quadratic in the rates, so halving them quarters it.
    _, base = _error(0.0, True)
    errs = [np.max(np.abs(_error(eps, True)[1] - base)) for eps in (0.4, 0.2, 0.1)]
    orders = [math.log2(errs[i] / errs[i + 1]) for i in range(2)]
    for p in orders:
        assert p == pytest.approx(2.0, abs=0.1)


def test_papers_homogeneous_first_approximation_does_not_converge() -> None:
    # Without the zeroth-order torque the error does not shrink with the rates: it is the
    # precession the torque drives, |q_r| t, whatever the rates.
    t, e1 = _error(0.2, False)
    _, e2 = _error(0.1, False)
    n1, n2 = np.max(np.abs(e1)), np.max(np.abs(e2))
    assert n1 / n2 == pytest.approx(1.0, abs=0.01)
    prec = ap.first_approximation(paper(0.0, 0.3)).precession_rates
    assert n1 == pytest.approx(max(abs(x) for x in prec) * t[-1], rel=0.05)


# --- the paper's numbers (each test says what it shows) ------------------------------


def test_papers_printed_coefficients_reproduced_or_not() -> None:
    # Purpose: which printed example values of A1...B3 (alpha0 = beta0 = 0) the derived
    # coefficients reproduce, to the printed two digits.
    der = ap.first_approximation(paper()).coefficients
    printed = pf.printed_example_coefficients(0.0, 0.0)
    reproduced = {
        n: abs(getattr(der, n) - getattr(printed, n)) <= 0.05 * abs(getattr(printed, n))
        for n in ap.COEFFICIENT_NAMES
        if getattr(printed, n) != 0.0
    }
    # A3 = B2 = m l a0 are reproduced; A2 (printed Je c, derived 2 Je c), B1 (printed with
    # the rounded c = 4e-5: 9.6e-9 against 9.2e-9) and B3 (printed 9.07e-5, derived
    # H c + m l g = 4.68e-4) are not; the printed A1 = 0 misses H c = 1.68e-5.
    assert reproduced == {"A2": False, "A3": True, "B1": True, "B2": True, "B3": False}
    assert printed.A1 == 0.0
    fa = ap.first_approximation(paper())
    assert der.A1 == pytest.approx(fa.conditions.h * fa.shorthand.c, rel=1e-4)


def test_papers_printed_characteristic_equation_16() -> None:
    # Purpose: the printed 14e-8 lambda^4 + 1.88 lambda^2 = 0.  Both coefficients are ten
    # times Je^2 and H^2; the ratio, and so omega0 ~ 3640 rad/s (580 Hz), is reproduced.
    fa = ap.first_approximation(paper())
    c4, _, c2, _, _ = fa.characteristic.coefficients
    p4, _, p2, _, _ = pf.PRINTED_POLYNOMIAL_16
    assert p4 / c4 == pytest.approx(10.0, rel=0.01)
    assert p2 / c2 == pytest.approx(10.0, rel=0.01)
    assert fa.nutation_frequency == pytest.approx(pf.PRINTED_NUTATION_FREQUENCY, rel=3e-3)
    assert fa.characteristic.nutation_frequency_hz == pytest.approx(
        pf.PRINTED_NUTATION_HZ, rel=3e-3
    )
    # The printed double zero root is a north-seeking pair +-i*sqrt(A1 B3 - A3 B2)/H.
    slow = fa.characteristic.slow_roots
    cf = fa.coefficients
    assert abs(slow[0].imag) == pytest.approx(
        math.sqrt(cf.A1 * cf.B3 - cf.A3 * cf.B2) / (fa.conditions.h - cf.B1), rel=1e-6
    )


# --- input --------------------------------------------------------------------------


def test_bad_inputs_name_the_argument() -> None:
    with pytest.raises(InputError, match=r"scenario must be a gyrocompass\.Scenario; got str"):
        ap.first_approximation("paper.toml")  # type: ignore[arg-type]
    fa = ap.first_approximation(paper(0, 0, 0.01, 0))
    with pytest.raises(InputError, match="t must be finite, non-negative"):
        fa.evaluate([-1.0, 0.0])
    with pytest.raises(InputError, match="t must be a non-empty 1-D array"):
        fa.evaluate(np.zeros((2, 2)))


def test_coefficient_comparison_differences_are_consistent() -> None:
    # The symbolic difference (derived - printed), evaluated, must equal the difference
    # of the two numbers, at a point where every difference is non-zero.
    s = paper(0.4, 0.3)
    vals = pe.values(s)
    for row in pe.compare_coefficients(s):
        value = float(
            sx.from_paper_notation(row.difference_expression).subs(
                vals | {dv.w0x: -vals[sx.k], dv.w0y: vals[sx.b], dv.w0z: vals[sx.a]}
            )
        )
        # The numeric difference cancels digits: rounding of the larger value, 1e-15 of it.
        scale = max(abs(row.derived), abs(row.printed))
        assert value == pytest.approx(row.difference, rel=1e-9, abs=1e-15 * scale)
        assert not row.agrees
    # The printed A3 lacks the gyroscopic H d sin(beta0) that makes K symmetric.
    a3 = next(r for r in pe.compare_coefficients(s) if r.name == "A3")
    assert sp.simplify(a3.difference_expression.coeff(dv.H) - sx.d * sp.sin(sx.beta_0)) == 0

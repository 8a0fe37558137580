"""The paper's printed eqs. (6), (9)-(11) against the derived equations: the reported
differences are real, they are all there is (a symbolic identity by a route other than
the comparison's own), and they agree with a numerical evaluation of both sides."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from gyrocompass.equations import _generated as gen
from gyrocompass.equations import derivation as dv
from gyrocompass.equations import paper as pp


@pytest.fixture(scope="module")
def comparison() -> pp.PaperComparison:
    return pp.compare_with_paper()


def _zero_by_exponentials(expr: sp.Expr) -> bool:
    """True if ``expr`` (a trigonometric polynomial) vanishes identically: written with
    exponentials and expanded, a Laurent polynomial in e^{i alpha}, e^{i beta} is zero
    exactly when all its coefficients are.  Independent of the comparison's canonical
    form."""
    return sp.expand(sp.expand(expr).rewrite(sp.exp)) == 0


def _in_b_k(expr: sp.Expr) -> sp.Expr:
    """c, d in terms of b, k and alpha (identities checked in the first test)."""
    return expr.subs(
        {
            pp.c: pp.b * sp.cos(pp.al) + pp.k * sp.sin(pp.al),
            pp.d: pp.b * sp.sin(pp.al) - pp.k * sp.cos(pp.al),
        }
    )


def test_shorthand_is_the_frame_rate_of_eq_1() -> None:
    defs = pp.shorthand_definitions()
    rates = dv.derive_base_kinematics().rates
    # omega_0x = -k, omega_0y = b, omega_0z = a for steady motion.
    for expr, short in zip(rates, (-defs[pp.k], defs[pp.b], defs[pp.a]), strict=True):
        assert sp.simplify(expr - short) == 0
    # u = d and s = -c, and c, d in terms of b, k.
    u = rates[0] * sp.cos(pp.al) + rates[1] * sp.sin(pp.al)
    s = rates[0] * sp.sin(pp.al) - rates[1] * sp.cos(pp.al)
    assert sp.simplify(sp.expand_trig(u - defs[pp.d])) == 0
    assert sp.simplify(sp.expand_trig(s + defs[pp.c])) == 0
    bk = {pp.b: defs[pp.b], pp.k: defs[pp.k]}
    assert sp.simplify(sp.expand_trig(_in_b_k(pp.c).subs(bk) - defs[pp.c])) == 0
    assert sp.simplify(sp.expand_trig(_in_b_k(pp.d).subs(bk) - defs[pp.d])) == 0


def test_printed_equations_with_the_corrections_are_the_derived_ones(
    comparison: pp.PaperComparison,
) -> None:
    derived = pp.derived_equations()
    printed = {
        "(6) alpha": pp.equation_6(physical=False).alpha,
        "(6) beta": pp.equation_6(physical=False).beta,
        "(9)-(10) alpha": pp.equation_9().alpha,
        "(9),(11) beta": pp.equation_9().beta,
    }
    for eq in comparison.equations:
        der = derived.alpha if eq.equation.endswith("alpha") else derived.beta
        corrected = eq.normalisation * printed[eq.equation] + sum(
            (dif.expression for dif in eq.differences), sp.Integer(0)
        )
        assert _zero_by_exponentials(_in_b_k(der - corrected)), eq.equation
        # ... and without the corrections they are not the same equation.
        assert not _zero_by_exponentials(_in_b_k(der - eq.normalisation * printed[eq.equation]))


def test_each_reported_difference_is_real(comparison: pp.PaperComparison) -> None:
    rng = np.random.default_rng(3)
    syms = sorted(
        set().union(*(dif.expression.free_symbols for dif in comparison.differences)), key=str
    )
    values = dict(zip(syms, rng.uniform(0.3, 1.0, len(syms)), strict=True))
    assert comparison.differences
    for dif in comparison.differences:
        # O(1) inputs: a term that is really there is O(0.01..1), rounding would be 1e-16.
        assert abs(float(dif.expression.subs(values))) > 1e-3, (dif.equation, dif.term)
        assert dif.kind != "unexplained"


def test_second_route_numerical_evaluation(comparison: pp.PaperComparison) -> None:
    # The derived residual from the generated code, omega_0 from the generated eq. (1);
    # the printed (6) in omega, phi, v, R, K as typed; the reported differences with the
    # printed shorthand definitions.  derived - printed must equal their sum.
    defs = pp.shorthand_definitions()
    phys = (pp.omega, pp.R, pp.v, pp.K, pp.phi)
    args = [
        pp.al,
        pp.be,
        pp.ald,
        pp.bed,
        pp.aldd,
        pp.bedd,
        pp.Je,
        pp.H,
        pp.ml,
        pp.g,
        pp.a0x,
        pp.a0y,
        pp.a0z,
        *phys,
    ]
    eq6 = pp.equation_6(physical=True)
    rng = np.random.default_rng(11)
    by_name = {eq.equation: eq for eq in comparison.equations}
    for row, name in ((0, "(6) alpha"), (1, "(6) beta")):
        printed = sp.lambdify(args, (eq6.alpha, eq6.beta)[row], modules="math")
        total = sum((dif.expression for dif in by_name[name].differences), sp.Integer(0))
        diffs = sp.lambdify(args, total.subs(defs), modules="math")
        for _ in range(10):
            st = rng.uniform(-1.0, 1.0, 6)
            par = rng.uniform(0.5, 2.0, 4)
            acc = rng.uniform(-1.0, 1.0, 3)
            ph = (0.7, 1.3, 0.6, rng.uniform(-3.0, 3.0), rng.uniform(-1.2, 1.2))
            w0 = gen.base_rates(math, ph[4], ph[2], ph[3], ph[0], ph[1])
            res = gen.residuals(math, *st, *w0, 0.0, 0.0, 0.0, *acc, *par)[row]
            x = [*st, *par, *acc, *ph]
            gap = res - printed(*x)
            # O(1) terms: rounding ~1e-15; the differences themselves are O(0.1).
            assert gap == pytest.approx(diffs(*x), abs=1e-12)
    for eq in comparison.equations:
        assert eq.numeric_mismatch < 1e-13
        assert eq.numeric_difference > 1e-2  # the printed equation is really different


def test_normalisation_is_one(comparison: pp.PaperComparison) -> None:
    # Eqs. (6) and (9) carry J_e*alpha_ddot*cos^2(beta) and J_e*beta_ddot, as derived.
    for eq in comparison.equations:
        assert eq.normalisation == 1


def test_verdicts_match_the_hand_derivation(comparison: pp.PaperComparison) -> None:
    # What the hand comparison in docs/steady-state-and-modes.md finds, slip by slip.
    found = {(d.equation, d.term, d.kind) for d in comparison.differences}
    assert found == {
        ("(6) alpha", "J_e*(b^2 - k^2)*sin(2 alpha)*cos(beta)^2", "sign"),
        ("(6) beta", "J_e*c*(a + alpha_dot)*cos(2 beta)", "dropped"),
        ("(9)-(10) alpha", "J_e*(alpha_dot + a)*beta_dot*sin(2 beta)", "sign"),
        ("(9)-(10) alpha", "J_e*(b^2 - k^2)*sin(2 alpha)*cos(beta)^2", "sign"),
        ("(9),(11) beta", "J_e*c*(a + alpha_dot)*cos(2 beta)", "dropped"),
        ("(9),(11) beta", "H*(a*cos(beta) - c*sin(beta))", "sign"),
    }


def test_sizes_at_the_example(comparison: pp.PaperComparison) -> None:
    # At alpha = beta = 0 with alpha_dot = 0.01 rad/s the largest elevation term is the
    # gyroscopic H*alpha_dot; the sign slip of (11) is 2 H a, so its relative size is
    # 2 a / alpha_dot; the dropped term is J_e c (a + alpha_dot) with c = b there.
    ex = comparison.example
    om, phi, v, r, k_ = ex.earth_rate, ex.latitude, ex.speed, ex.earth_radius, ex.course
    a = om * math.sin(phi) + v / r * math.sin(k_) * math.tan(phi)
    b = om * math.cos(phi) + v / r * math.sin(k_)
    state = "nutation at alpha = beta = 0"
    by_term = {(d.equation, d.term): d for d in comparison.differences}

    def size(eq: str, term: str) -> pp.TermSize:
        return next(s for s in by_term[(eq, term)].sizes if s.state == state)

    slip = size("(9),(11) beta", "H*(a*cos(beta) - c*sin(beta))")
    assert slip.size == pytest.approx(2 * ex.h * a, rel=1e-12)
    assert slip.relative_size == pytest.approx(2 * a / 0.01, rel=1e-12)
    dropped = size("(6) beta", "J_e*c*(a + alpha_dot)*cos(2 beta)")
    assert dropped.size == pytest.approx(ex.je * b * (a + 0.01), rel=1e-12)
    assert dropped.relative_size == pytest.approx(ex.je * b * (a + 0.01) / (ex.h * 0.01), rel=1e-12)
    # The sin(2 alpha) and sin(2 beta) slips vanish at alpha = beta = 0 ...
    assert size("(6) alpha", "J_e*(b^2 - k^2)*sin(2 alpha)*cos(beta)^2").size == 0.0
    # ... but not once the axis is displaced.
    moved = by_term[("(9)-(10) alpha", "J_e*(alpha_dot + a)*beta_dot*sin(2 beta)")]
    assert moved.size_at_example > 0.0 and moved.relative_size > 1e-7


def test_to_dict_is_json(comparison: pp.PaperComparison) -> None:
    import json

    data = json.loads(json.dumps(comparison.to_dict(), allow_nan=False))
    assert [e["equation"] for e in data["equations"]] == [
        "(6) alpha",
        "(6) beta",
        "(9)-(10) alpha",
        "(9),(11) beta",
    ]
    first = data["equations"][0]["differences"][0]
    assert set(first) >= {"equation", "term", "expression", "size_at_example", "relative_size"}


def test_printed_eq_3_and_4_are_right_so_the_slips_arise_in_eq_6() -> None:
    # Eq. (3) and the derivatives dT/d(alpha), dT/d(beta) of eq. (4), typed as printed,
    # against T of eq. (2) differentiated here: they agree, so every slip found above
    # entered when (4) was assembled into (6), or when (6) was rewritten as (9)-(11).
    al, be, ad, bd = dv.alpha, dv.beta, dv.alpha_dot, dv.beta_dot
    wx, wy, wz, je, j0, h = dv.w0x, dv.w0y, dv.w0z, dv.Je, dv.J0, dv.H
    gd = sp.Symbol("gamma_dot")
    s = wx * sp.sin(al) - wy * sp.cos(al)
    u = wx * sp.cos(al) + wy * sp.sin(al)
    w = wz + ad
    om = (bd + u, -s * sp.cos(be) + w * sp.sin(be) + gd, s * sp.sin(be) + w * sp.cos(be))
    derived = dv.derive().omega_resal
    spin = sp.Derivative(sp.Function("gamma", real=True)(dv.t), dv.t)
    for printed, ours in zip(om, derived, strict=True):
        assert sp.simplify(printed - ours.subs(spin, gd)) == 0
    kinetic = (je * (om[0] ** 2 + om[2] ** 2) + j0 * om[1] ** 2) / 2
    spun = {gd: sp.solve(sp.Eq(j0 * om[1], h), gd)[0]}  # J_0 omega_y = H after differentiating
    half = sp.Rational(1, 2)
    dt_da = je * (
        -bd * s
        + half * u * w * sp.sin(2 * be)
        - (half * (wx**2 - wy**2) * sp.sin(2 * al) - wx * wy * sp.cos(2 * al)) * sp.cos(be) ** 2
    ) - h * u * sp.cos(be)
    dt_db = je * (-half * (w**2 - s**2) * sp.sin(2 * be) + w * s * sp.cos(2 * be)) + h * (
        w * sp.cos(be) + s * sp.sin(be)
    )
    assert _zero_by_exponentials(sp.diff(kinetic, al).subs(spun) - dt_da)
    assert _zero_by_exponentials(sp.diff(kinetic, be).subs(spun) - dt_db)


def test_printed_eq_11_puts_the_tilt_on_the_wrong_side() -> None:
    # Consequence of the sign slip in (11): at rest, (9)-(11) balance H*a*cos(beta) with
    # the wrong sign, tan(beta*) ~ -H w0z/(m l g - H w_h), against the derived
    # +H w0z/(m l g + H w_h).  Solved here from the printed and derived equations.
    ex = pp.PaperExample(acceleration=(0.0, 0.0, 0.0))
    vals = ex.values()
    defs = pp.shorthand_definitions()
    rest = {pp.ald: 0, pp.bed: 0, pp.aldd: 0, pp.bedd: 0}
    cd = {pp.c: defs[pp.c], pp.d: defs[pp.d]}

    def steady(eqs: pp.PrintedEquations, guess: tuple[float, float]) -> tuple[float, float]:
        res = [e.subs(rest).subs(cd).subs(vals) for e in (eqs.alpha, eqs.beta)]
        sol = sp.nsolve(res, [pp.al, pp.be], guess, prec=30)
        return float(sol[0]), float(sol[1])

    _, beta_printed = steady(pp.equation_9(), (0.1, -0.06))
    _, beta_derived = steady(pp.derived_equations(), (0.1, 0.06))
    a, b, k = vals[pp.a], vals[pp.b], vals[pp.k]
    mlg, h, wh = ex.ml * ex.gravity, ex.h, math.hypot(b, k)
    # J_e terms shift either by ~J_e*omega/H ~ 1e-8 relative.
    assert math.tan(beta_printed) == pytest.approx(-h * a / (mlg - h * wh), rel=1e-6)
    assert math.tan(beta_derived) == pytest.approx(h * a / (mlg + h * wh), rel=1e-6)


def test_bad_arguments_are_reported() -> None:
    from gyrocompass.model import InputError

    with pytest.raises(InputError, match="states must be a non-empty sequence"):
        pp.compare_with_paper(states=())
    with pytest.raises(InputError, match="example must be a PaperExample; got dict"):
        pp.compare_with_paper(example={})  # type: ignore[arg-type]

"""Rows of the reproduction table for the printed (22)–(23) term by term against the
derived second approximation, and for the printed numerical :math:`A_1 \\dots B_3` at
:math:`\\beta_0 \\ne 0`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import sympy as sp

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import printed_numbers as pf
from gyrocompass.analysis.approximation.symbolic import expansion as sx
from gyrocompass.analysis.approximation.symbolic import printed_expressions as pe
from gyrocompass.model import InitialState, Scenario
from gyrocompass.paper import _generated as generated
from gyrocompass.paper.table import Row

#: The expansion point of the term-by-term rows: both angles non-zero, so that no term
#: of (22)-(23) vanishes by a sine of zero.
TERM_POINT = (0.2, 0.3)


def _numbers(sc: Scenario) -> dict[sp.Symbol, float]:
    cond = ap.Conditions.of(sc)
    return dict(zip(sx.PARAMETERS, cond.values(), strict=True))


def _monomial_name(mon: tuple[int, ...], names: Sequence[str]) -> str:
    parts = [n if p == 1 else f"{n}²" for n, p in zip(names, mon, strict=True) if p]
    return "·".join(parts)


def _at_point(sc: Scenario, alpha0: float, beta0: float) -> Scenario:
    return replace(sc, initial=InitialState(alpha0, beta0, 0.0, 0.0))


#: The second-approximation quantities of the left sides of (22)-(23).
_SECOND = (pe.al2, pe.be2, pe.ald2, pe.bed2, pe.aldd2, pe.bedd2)
_SIDES = (("right side", sx.SMALL), ("left side", _SECOND))
_NAMES = {
    "right side": ("α1", "β1", "α̇1", "β̇1", "α̈1", "β̈1"),
    "left side": ("α2", "β2", "α̇2", "β̇2", "α̈2", "β̈2"),
}


def derived_terms() -> list[tuple[str, str, tuple[int, ...], sp.Expr]]:
    """The derived (22)-(23), term by term: (equation, side, monomial exponents in the
    side's small quantities, coefficient as an expression in
    :data:`~gyrocompass.analysis.approximation.PARAMETERS`).  Symbolic (SymPy seconds):
    :mod:`gyrocompass.paper.codegen` writes it into :mod:`gyrocompass.paper._generated`."""
    ex = sx.second_approximation_expressions()
    lhs = (
        ex.mass * sp.Matrix([pe.aldd2, pe.bedd2])
        + ex.velocity * sp.Matrix([pe.ald2, pe.bed2])
        + ex.stiffness * sp.Matrix([pe.al2, pe.be2])
    )
    out = []
    for i, eq in enumerate(("(22)", "(23)")):
        for (side, small), expr in zip(_SIDES, (ex.rhs[i], lhs[i]), strict=True):
            poly = sp.Poly(sp.expand(expr), *small)
            out += [(eq, side, mon, cf) for mon, cf in sorted(poly.as_dict().items())]
    return out


def printed_terms() -> list[tuple[str, str, tuple[int, ...], sp.Expr]]:
    """The printed (22)-(23), term by term, as :func:`derived_terms` gives the derived
    ones: each coefficient an expression in
    :data:`~gyrocompass.analysis.approximation.PARAMETERS` and the printed coefficients
    :func:`printed_coefficient_symbols` (the shorthand a, b, c, d, k replaced by the base rates).
    Symbolic: :mod:`gyrocompass.paper.codegen` writes it into
    :mod:`gyrocompass.paper._generated`."""
    out = []
    for i, eq in enumerate(("(22)", "(23)")):
        printed_sides = (pe.RHS_22_23[i], pe.LHS_22_23[i])
        for (side, small), printed in zip(_SIDES, printed_sides, strict=True):
            poly = sp.Poly(sp.expand(sx.from_paper_notation(sp.sympify(printed))), *small)
            out += [(eq, side, mon, cf) for mon, cf in sorted(poly.as_dict().items())]
    return out


def printed_coefficient_symbols() -> tuple[sp.Symbol, ...]:
    """The symbols of the printed :math:`A_1 \\dots B_3` in (22)-(23), in the order of
    :data:`~gyrocompass.analysis.approximation.COEFFICIENT_NAMES`."""
    return tuple(getattr(pe, f"{n}s") for n in ap.COEFFICIENT_NAMES)


def equation_24_is_16() -> bool:
    """Whether the operator of the derived (22)-(23), whose determinant is (24), is that
    of the first approximation (16): ``(24) - (16)`` simplifies to zero."""
    second = sx.second_approximation_expressions().characteristic.as_expr()
    first = sx.first_approximation_expressions().characteristic.as_expr()
    return bool(sp.simplify(second - first) == 0)


def _by_side(
    keys: Sequence[tuple[str, str, tuple[int, ...]]], values: Sequence[float]
) -> dict[tuple[str, str], dict[tuple[int, ...], float]]:
    """Generated coefficients grouped by (equation, side), keyed by monomial."""
    out: dict[tuple[str, str], dict[tuple[int, ...], float]] = {}
    for (eq, side, mon), value in zip(keys, values, strict=True):
        out.setdefault((eq, side), {})[mon] = float(value)
    return out


def second_approximation_rows(sc: Scenario) -> list[Row]:
    """The printed (22)–(23) against the derived second approximation, term by term, at
    :data:`TERM_POINT`: the coefficient of each second-order product on the right and of
    each second-approximation quantity on the left.  Both sides' coefficients come from
    :mod:`gyrocompass.paper._generated` (:func:`derived_terms` and :func:`printed_terms`,
    evaluated for ``sc``)."""
    point = _at_point(sc, *TERM_POINT)
    vals = _numbers(point)
    printed_coeffs = pf.printed_coefficients(point)
    coeff_vals = [getattr(printed_coeffs, n) for n in ap.COEFFICIENT_NAMES]
    derived = _by_side(
        generated.SECOND_ORDER_TERMS, generated.second_order_terms(math, *vals.values())
    )
    printed = _by_side(
        generated.PRINTED_SECOND_ORDER_TERMS,
        generated.printed_second_order_terms(math, *vals.values(), *coeff_vals),
    )
    rows: list[Row] = []
    for eq in ("(22)", "(23)"):
        for side, _ in _SIDES:
            d, p = derived.get((eq, side), {}), printed.get((eq, side), {})
            for mon in sorted(set(d) | set(p), reverse=True):
                dv_, pv = d.get(mon, 0.0), p.get(mon, 0.0)
                scale = max(abs(x) for x in (*d.values(), *p.values()))
                if max(abs(dv_), abs(pv)) <= 1e-12 * scale:
                    continue
                note = (
                    "the printed equation has no such term"
                    if pv == 0.0
                    else "the derived equation has no such term"
                    if dv_ == 0.0
                    else f"derived/printed = {dv_ / pv:.4g}"
                )
                rows.append(
                    Row(
                        f"{eq} {side}: coefficient of {_monomial_name(mon, _NAMES[side])}",
                        eq,
                        f"{pv:.6g}",
                        dv_,
                        None,
                        "SI",
                        f"at α0 = {TERM_POINT[0]}, β0 = {TERM_POINT[1]} rad: {note}",
                    )
                )
    return rows


#: The elevation of the rows of A1...B3 at beta0 != 0, rad (as in the report's figure).
COEFFICIENT_BETA0 = 0.3


def coefficient_rows_beta0(sc: Scenario) -> list[Row]:
    """The printed numerical :math:`A_1 \\dots B_3` of the example at
    :math:`\\beta_0 =` :data:`COEFFICIENT_BETA0` against the derived ones."""
    point = _at_point(sc, 0.0, COEFFICIENT_BETA0)
    derived = ap.first_approximation(point).coefficients
    formula = pf.printed_coefficients(point)
    printed = pf.printed_example_coefficients(0.0, COEFFICIENT_BETA0)
    rows = []
    for name in ap.COEFFICIENT_NAMES:
        value = getattr(derived, name)
        rows.append(
            Row(
                f"{name} at β0 = {COEFFICIENT_BETA0}",
                "(16), example",
                f"{getattr(printed, name):.3g}",
                value,
                None,
                "N·m·s" if name in ("A2", "B1") else "N·m",
                f"printed numerical formula at α0 = 0, β0 = {COEFFICIENT_BETA0} rad; the "
                f"printed symbolic formula gives {getattr(formula, name):.3g}",
            )
        )
    return rows

"""The paper's printed equations of motion, and their term-by-term comparison with ours.

Levchuk & Tsidylo print the equations of motion twice: in full as eq. (6), and as
eq. (9) with right-hand sides (10), (11) in the shorthand

.. math::

    a = \\omega\\sin\\varphi + \\tfrac vR\\sin K\\tan\\varphi,\\quad
    b = \\omega\\cos\\varphi + \\tfrac vR\\sin K,\\quad
    k = \\tfrac vR\\cos K,

    c = \\omega\\cos\\varphi\\cos\\alpha + \\tfrac vR\\sin(K+\\alpha),\\quad
    d = \\omega\\cos\\varphi\\sin\\alpha - \\tfrac vR\\cos(K+\\alpha).

They are typed here exactly as printed (:func:`equation_6`, :func:`equation_9`) and
compared with the equations derived in :mod:`gyrocompass.equations.derivation`, taken
with :math:`\\dot{\\boldsymbol\\omega}_0 = 0` as the paper takes :math:`v, K, \\varphi`
constant.  For steady motion eq. (1) gives :math:`\\omega_{0x} = -k`,
:math:`\\omega_{0y} = b`, :math:`\\omega_{0z} = a`, and the two combinations the derived
equations are written in are :math:`u = \\omega_{0x}\\cos\\alpha + \\omega_{0y}\\sin\\alpha
= d` and :math:`s = \\omega_{0x}\\sin\\alpha - \\omega_{0y}\\cos\\alpha = -c`.

How the comparison works (:func:`compare_with_paper`):

1. Each equation is a residual, left side minus right side.  A printed residual is
   scaled so that its coefficient of :math:`\\ddot\\alpha` (:math:`\\ddot\\beta`) equals
   the derived one (the factor is reported; it is 1 for every equation here).
2. Both residuals are written in the shorthand, :math:`c` and :math:`d` replaced by
   :math:`b\\cos\\alpha + k\\sin\\alpha` and :math:`b\\sin\\alpha - k\\cos\\alpha`
   (identities of the printed definitions), expanded into monomials of
   :math:`\\sin, \\cos` of :math:`\\alpha, \\beta` reduced by
   :math:`\\sin^2 + \\cos^2 = 1` -- a canonical form, so that two expressions are equal
   exactly when their monomials are.
3. Each residual is decomposed, exactly (rational arithmetic), on a basis of named
   structures -- the terms in which the paper writes the equation, such as
   :math:`J_e(\\dot\\alpha + a)\\dot\\beta\\sin 2\\beta`.  A term whose derived and
   printed coefficients differ is a :class:`TermDifference`; anything outside the
   basis would be reported as an unexplained remainder.
4. A second, independent route checks the verdicts numerically: at random states and
   parameters, the derived residual from the generated code (with
   :math:`\\boldsymbol\\omega_0` from the generated eq. (1)) minus the printed residual
   evaluated in the physical variables :math:`\\omega, \\varphi, v, R, K` must equal the
   sum of the reported differences evaluated with the printed shorthand definitions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from gyrocompass.equations import _generated as gen
from gyrocompass.equations.printed import (
    DEFAULT_STATES,
    RPM,
    ExampleState,
    H,
    Je,
    K,
    PaperExample,
    PrintedEquations,
    R,
    Structure,
    a,
    a0x,
    a0y,
    a0z,
    al,
    ald,
    aldd,
    b,
    be,
    bed,
    bedd,
    c,
    canonical,
    d,
    decompose,
    derived_equations,
    equation_6,
    equation_9,
    g,
    half,
    k,
    ml,
    named_terms,
    omega,
    phi,
    shorthand_definitions,
    v,
)
from gyrocompass.model import InputError

__all__ = [
    "DEFAULT_STATES",
    "RPM",
    "EquationComparison",
    "ExampleState",
    "H",
    "Je",
    "K",
    "PaperComparison",
    "PaperExample",
    "PrintedEquations",
    "R",
    "Structure",
    "TermDifference",
    "TermSize",
    "a",
    "a0x",
    "a0y",
    "a0z",
    "al",
    "ald",
    "aldd",
    "b",
    "be",
    "bed",
    "bedd",
    "c",
    "canonical",
    "compare_with_paper",
    "d",
    "decompose",
    "derived_equations",
    "equation_6",
    "equation_9",
    "g",
    "half",
    "k",
    "ml",
    "omega",
    "phi",
    "shorthand_definitions",
    "v",
]

# --- the comparison ---------------------------------------------------------------------


@dataclass(frozen=True)
class TermSize:
    """Size of a term at one example state: N·m, and relative to the largest term of the
    derived equation there."""

    state: str
    size: float
    relative_size: float


@dataclass(frozen=True)
class TermDifference:
    """One term in which the derived and the printed equation differ.

    Attributes
    ----------
    equation
        Which printed equation, e.g. ``"(6) alpha"``.
    term
        The structure (basis term) concerned, or ``"remainder"``.
    expression
        Derived minus printed for this term (shorthand, :math:`a, b, c, d, k`).
    derived_coefficient, printed_coefficient
        Coefficients of the structure in each (after normalisation).
    kind
        ``"sign"`` (printed = −derived), ``"dropped"`` (printed 0), ``"spurious"``
        (derived 0), ``"factor"`` (printed = 2× or ½× derived), ``"coefficient"`` (other),
        ``"unexplained"`` (outside the basis).
    sizes
        :class:`TermSize` of ``expression`` at each example state.
    """

    equation: str
    term: str
    expression: sp.Expr
    derived_coefficient: sp.Rational
    printed_coefficient: sp.Rational
    kind: str
    sizes: tuple[TermSize, ...]

    @property
    def size_at_example(self) -> float:
        """Largest size over the example states, N·m."""
        return max(s.size for s in self.sizes)

    @property
    def relative_size(self) -> float:
        """Largest relative size over the example states."""
        return max(s.relative_size for s in self.sizes)

    def to_dict(self) -> dict[str, Any]:
        return {
            "equation": self.equation,
            "term": self.term,
            "expression": str(self.expression),
            "latex": sp.latex(self.expression),
            "derived_coefficient": str(self.derived_coefficient),
            "printed_coefficient": str(self.printed_coefficient),
            "kind": self.kind,
            "size_at_example": self.size_at_example,
            "relative_size": self.relative_size,
            "sizes": [
                {"state": s.state, "size": s.size, "relative_size": s.relative_size}
                for s in self.sizes
            ],
        }


@dataclass(frozen=True)
class EquationComparison:
    """One printed equation against the derived one.

    Attributes
    ----------
    equation
        E.g. ``"(9)-(10) alpha"``.
    normalisation
        Factor the printed residual was multiplied by so that its coefficient of the
        second derivative equals the derived one.
    terms
        ``(structure, derived coefficient, printed coefficient)`` for every basis term.
    differences
        The terms that differ.
    largest_term
        Size of the largest derived term at each example state, N·m.
    numeric_mismatch
        The second route: max over random states of
        |(derived − printed) − Σ differences| / Σ|derived terms|, numerically; rounding
        level when the verdicts are right.
    numeric_difference
        max over the same states of |derived − printed| / Σ|derived terms|: nonzero when
        there is a real difference.
    """

    equation: str
    normalisation: sp.Expr
    terms: tuple[tuple[str, sp.Rational, sp.Rational], ...]
    differences: tuple[TermDifference, ...]
    largest_term: tuple[TermSize, ...]
    numeric_mismatch: float
    numeric_difference: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "equation": self.equation,
            "normalisation": str(self.normalisation),
            "terms": [{"term": t, "derived": str(x), "printed": str(y)} for t, x, y in self.terms],
            "differences": [dif.to_dict() for dif in self.differences],
            "largest_term": [{"state": s.state, "size": s.size} for s in self.largest_term],
            "numeric_mismatch": self.numeric_mismatch,
            "numeric_difference": self.numeric_difference,
        }


@dataclass(frozen=True)
class PaperComparison:
    """The derived equations against the paper's eqs. (6) and (9)-(11).

    Attributes
    ----------
    equations
        One :class:`EquationComparison` per printed equation.
    example
        The inputs used for the sizes.
    states
        The example states.
    """

    equations: tuple[EquationComparison, ...]
    example: PaperExample
    states: tuple[ExampleState, ...]

    @property
    def differences(self) -> tuple[TermDifference, ...]:
        """Every :class:`TermDifference`, equation by equation."""
        return tuple(dif for eq in self.equations for dif in eq.differences)

    def to_dict(self) -> dict[str, Any]:
        return {
            "states": [
                {
                    "name": s.name,
                    "alpha_rad": s.alpha,
                    "beta_rad": s.beta,
                    "alpha_rate_rad_s": s.alpha_rate,
                    "beta_rate_rad_s": s.beta_rate,
                }
                for s in self.states
            ],
            "equations": [eq.to_dict() for eq in self.equations],
        }


def _kind(derived: sp.Rational, printed: sp.Rational) -> str:
    if printed == 0:
        return "dropped"
    if derived == 0:
        return "spurious"
    if printed == -derived:
        return "sign"
    if printed in (2 * derived, derived / 2):
        return "factor"
    return "coefficient"


_STATE_SYMS = (al, be, ald, bed, aldd, bedd)
_PARAM_SYMS = (Je, H, ml, g, a0x, a0y, a0z, a, b, c, d, k)


def _evaluate(expr: sp.Expr, values: dict[sp.Symbol, float]) -> float:
    fn = sp.lambdify([*_STATE_SYMS, *_PARAM_SYMS], expr, modules="math")
    return float(fn(*(values[s] for s in (*_STATE_SYMS, *_PARAM_SYMS))))


def _state_values(example: PaperExample, state: ExampleState) -> dict[sp.Symbol, float]:
    """Parameter and state numbers, second derivatives from the derived equations."""
    vals = example.values()
    w0 = gen.base_rates(
        math,
        example.latitude,
        example.speed,
        example.course,
        example.earth_rate,
        example.earth_radius,
    )
    acc = gen.accelerations(
        math,
        state.alpha,
        state.beta,
        state.alpha_rate,
        state.beta_rate,
        *w0,
        0.0,
        0.0,
        0.0,
        *example.acceleration,
        example.je,
        example.h,
        example.ml,
        example.gravity,
    )
    vals.update(
        {
            al: state.alpha,
            be: state.beta,
            ald: state.alpha_rate,
            bed: state.beta_rate,
            aldd: acc[0],
            bedd: acc[1],
        }
    )
    defs = shorthand_definitions()
    vals[c] = float(defs[c].subs(vals))
    vals[d] = float(defs[d].subs(vals))
    return vals


def _random_check(
    derived_row: int,
    printed: sp.Expr,
    derived_terms: sp.Expr,
    differences: sp.Expr,
    samples: int = 25,
    seed: int = 20120,
) -> tuple[float, float]:
    """Numerical second route (see the module notes): (max mismatch, max difference)."""
    defs = shorthand_definitions()
    phys = (omega, R, v, K, phi)
    args = [*_STATE_SYMS, Je, H, ml, g, a0x, a0y, a0z, *phys]
    f_printed = sp.lambdify(args, printed.subs(defs), modules="math")
    f_terms = sp.lambdify(args, derived_terms.subs(defs), modules="math")
    f_diff = sp.lambdify(args, differences.subs(defs), modules="math")
    rng = np.random.default_rng(seed)
    worst, largest = 0.0, 0.0
    for _ in range(samples):
        st = rng.uniform(-1.0, 1.0, 6)
        pa = rng.uniform(0.5, 2.0, 4)
        acc = rng.uniform(-1.0, 1.0, 3)
        ph = (
            rng.uniform(0.2, 1.0),
            rng.uniform(1.0, 2.0),
            rng.uniform(0.2, 1.0),
            rng.uniform(-math.pi, math.pi),
            rng.uniform(-1.2, 1.2),
        )
        w0 = gen.base_rates(math, ph[4], ph[2], ph[3], ph[0], ph[1])
        res = gen.residuals(math, *st, *w0, 0.0, 0.0, 0.0, *acc, *pa)[derived_row]
        x = [*st, *pa, *acc, *ph]
        scale = f_terms(*x)
        worst = max(worst, abs(res - f_printed(*x) - f_diff(*x)) / scale)
        largest = max(largest, abs(res - f_printed(*x)) / scale)
    return worst, largest


def _ratio(size: float, largest: float) -> float:
    """``size/largest``; a state where every term vanishes gives 0 (or inf for a term
    that does not)."""
    if largest > 0.0:
        return size / largest
    return 0.0 if size == 0.0 else math.inf


def _compare(
    label: str,
    row: str,
    derived: sp.Expr,
    printed: sp.Expr,
    example: PaperExample,
    states: tuple[ExampleState, ...],
) -> EquationComparison:
    basis = named_terms()[row]
    second = aldd if row == "alpha" else bedd
    factor = sp.simplify(sp.diff(derived, second) / sp.diff(printed, second))
    if factor.free_symbols:
        raise RuntimeError(
            f"{label}: the printed equation is not a constant multiple in "
            f"its second derivative (factor {factor})"
        )
    printed = factor * printed
    x_d, rest_d = decompose(derived, basis)
    x_p, rest_p = decompose(printed, basis)
    values = [_state_values(example, s) for s in states]
    sizes_of = [
        [abs(_evaluate(cf * s.expr, val)) for cf, s in zip(x_d, basis, strict=True)]
        for val in values
    ]
    largest = [max(row_) for row_ in sizes_of]
    diffs: list[TermDifference] = []
    pieces = [
        (s.name, (xd - xp) * s.expr, xd, xp, _kind(xd, xp))
        for s, xd, xp in zip(basis, x_d, x_p, strict=True)
        if xd != xp
    ]
    if rest_d != 0 or rest_p != 0:
        pieces.append(("remainder", rest_d - rest_p, sp.Integer(0), sp.Integer(0), "unexplained"))
    for name, expr, xd, xp, kind in pieces:
        sizes = tuple(
            TermSize(st.name, size, _ratio(size, big))
            for st, val, big in zip(states, values, largest, strict=True)
            for size in (abs(_evaluate(expr, val)),)
        )
        diffs.append(TermDifference(label, name, expr, xd, xp, kind, sizes))
    abs_terms = sp.Add(*(sp.Abs(cf * s.expr) for cf, s in zip(x_d, basis, strict=True)))
    mismatch, difference = _random_check(
        0 if row == "alpha" else 1, printed, abs_terms, sp.Add(*(p[1] for p in pieces))
    )
    return EquationComparison(
        equation=label,
        normalisation=factor,
        terms=tuple((s.name, xd, xp) for s, xd, xp in zip(basis, x_d, x_p, strict=True)),
        differences=tuple(diffs),
        largest_term=tuple(
            TermSize(st.name, big, 1.0) for st, big in zip(states, largest, strict=True)
        ),
        numeric_mismatch=mismatch,
        numeric_difference=difference,
    )


@cache
def _compare_cached(example: PaperExample, states: tuple[ExampleState, ...]) -> PaperComparison:
    derived = derived_equations()
    eq6 = equation_6(physical=False)
    eq9 = equation_9()
    rows = (
        ("(6) alpha", "alpha", derived.alpha, eq6.alpha),
        ("(6) beta", "beta", derived.beta, eq6.beta),
        ("(9)-(10) alpha", "alpha", derived.alpha, eq9.alpha),
        ("(9),(11) beta", "beta", derived.beta, eq9.beta),
    )
    return PaperComparison(
        tuple(_compare(lab, row, der, pr, example, states) for lab, row, der, pr in rows),
        example,
        states,
    )


def compare_with_paper(
    example: PaperExample | None = None, states: tuple[ExampleState, ...] | None = None
) -> PaperComparison:
    """Compare the derived equations with the paper's eqs. (6) and (9)-(11), term by term.

    Parameters
    ----------
    example
        Inputs for the sizes of the terms (default: the paper's example).
    states
        States at which the sizes are evaluated (default :data:`DEFAULT_STATES`).

    Returns
    -------
    PaperComparison
        For each printed equation, the coefficients of every structure in the derived and
        the printed form, the differences with their sizes, and the numerical check.

    Notes
    -----
    See the module notes for the method.  The derived equations in the paper's notation
    (:math:`w = a + \\dot\\alpha`) are

    .. math::

        J_e\\ddot\\alpha\\cos^2\\beta - J_e(\\dot\\alpha + a)\\dot\\beta\\sin2\\beta
        - 2J_e c\\dot\\beta\\cos^2\\beta - \\tfrac12 J_e a d\\sin2\\beta
        - J_e[\\tfrac12(b^2-k^2)\\sin2\\alpha - bk\\cos2\\alpha]\\cos^2\\beta
        + H(\\dot\\beta + d)\\cos\\beta = m l(a_{0x}\\cos\\alpha + a_{0y}\\sin\\alpha)\\sin\\beta,

        J_e\\ddot\\beta + J_e\\dot\\alpha c + \\tfrac12 J_e(w^2 - c^2)\\sin2\\beta
        + J_e c\\,w\\cos2\\beta - H(w\\cos\\beta - c\\sin\\beta)
        = m l[(a_{0x}\\sin\\alpha - a_{0y}\\cos\\alpha)\\cos\\beta - (a_{0z}+g)\\sin\\beta],

    where :math:`J_e c d = J_e[\\frac12(b^2-k^2)\\sin2\\alpha - bk\\cos2\\alpha]`.
    """
    if example is not None and not isinstance(example, PaperExample):
        raise InputError(f"example must be a PaperExample; got {type(example).__name__}")
    if states is not None:
        states = tuple(states)
        if not states or not all(isinstance(s, ExampleState) for s in states):
            raise InputError(
                "states must be a non-empty sequence of ExampleState; got "
                f"{[type(s).__name__ for s in states]}"
            )
    return _compare_cached(example or PaperExample(), tuple(states or DEFAULT_STATES))

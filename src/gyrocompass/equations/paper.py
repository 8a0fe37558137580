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
from gyrocompass.equations import derivation as dv
from gyrocompass.model import InputError
from gyrocompass.model._checks import finite, non_negative, positive

# The paper's shorthand (symbols) and its physical variables (the derivation's symbols).
a, b, c, d, k = sp.symbols("a b c d k", real=True)
omega, R, v, K, phi = dv.earth_rate, dv.earth_radius, dv.speed, dv.course, dv.phi
al, be, ald, bed, aldd, bedd = (
    dv.alpha,
    dv.beta,
    dv.alpha_dot,
    dv.beta_dot,
    dv.alpha_ddot,
    dv.beta_ddot,
)
Je, H, ml, g = dv.Je, dv.H, dv.ml, dv.g
a0x, a0y, a0z = dv.a0x, dv.a0y, dv.a0z
half = sp.Rational(1, 2)


@dataclass(frozen=True)
class PrintedEquations:
    """A pair of printed equations as residuals (left side minus right side).

    Attributes
    ----------
    label
        The paper's equation numbers.
    alpha, beta
        Residuals of the azimuth and elevation equations.
    """

    label: str
    alpha: sp.Expr
    beta: sp.Expr


def shorthand_definitions() -> dict[sp.Symbol, sp.Expr]:
    """The paper's :math:`a, b, c, d, k` (printed after eq. 11) in the physical variables."""
    return {
        a: omega * sp.sin(phi) + v / R * sp.sin(K) * sp.tan(phi),
        b: omega * sp.cos(phi) + v / R * sp.sin(K),
        c: omega * sp.cos(phi) * sp.cos(al) + v / R * sp.sin(K + al),
        d: omega * sp.cos(phi) * sp.sin(al) - v / R * sp.cos(K + al),
        k: v / R * sp.cos(K),
    }


def _eq6(a_: sp.Expr, b_: sp.Expr, c_: sp.Expr, d_: sp.Expr, k_: sp.Expr) -> PrintedEquations:
    """Eq. (6) as printed, with each printed combination passed in (all five occur in
    the print literally: e.g. :math:`\\omega\\cos\\varphi\\cos\\alpha + \\frac vR
    \\sin(K+\\alpha)` is :math:`c`)."""
    cb, sb, s2b = sp.cos(be), sp.sin(be), sp.sin(2 * be)
    lhs_a = Je * (
        aldd * cb**2
        - (ald + a_) * bed * s2b
        - 2 * bed * c_ * cb**2
        - half * a_ * d_ * s2b
        + (half * (b_**2 - k_**2) * sp.sin(2 * al) + b_ * k_ * sp.cos(2 * al)) * cb**2
    ) + H * ((bed + d_) * cb)
    rhs_a = ml * (a0x * sp.cos(al) + a0y * sp.sin(al)) * sb
    lhs_b = Je * (bedd + ald * c_ + half * ((a_ + ald) ** 2 - c_**2) * s2b) - H * (
        (a_ + ald) * cb - c_ * sb
    )
    rhs_b = ml * ((a0x * sp.sin(al) - a0y * sp.cos(al)) * cb - (a0z + g) * sb)
    return PrintedEquations("(6)", lhs_a - rhs_a, lhs_b - rhs_b)


def equation_6(physical: bool = True) -> PrintedEquations:
    """Eq. (6) as printed: in :math:`\\omega, \\varphi, v, R, K` (``physical=True``, the
    printed form) or in the shorthand symbols :math:`a, b, c, d, k`."""
    if physical:
        defs = shorthand_definitions()
        return _eq6(defs[a], defs[b], defs[c], defs[d], defs[k])
    return _eq6(a, b, c, d, k)


def equation_9() -> PrintedEquations:
    """Eq. (9) with :math:`Q_1` of eq. (10) and :math:`Q_2` of eq. (11), as printed, in
    the shorthand :math:`a, b, c, d, k`."""
    cb, sb, s2b = sp.cos(be), sp.sin(be), sp.sin(2 * be)
    q1 = (
        -Je * ((ald + a) * bed * s2b - 2 * bed * c * cb**2)
        + Je
        * (
            half * a * d * s2b
            - (half * (b**2 - k**2) * sp.sin(2 * al) + b * k * sp.cos(2 * al)) * cb**2
        )
        - H * d * cb
        + ml * (a0x * sp.cos(al) + a0y * sp.sin(al)) * sb
    )
    q2 = (
        -Je * ald * c
        - half * Je * ((a + ald) ** 2 - c**2) * s2b
        - H * (a * cb - c * sb)
        + ml * ((a0x * sp.sin(al) - a0y * sp.cos(al)) * cb - (a0z + g) * sb)
    )
    res_a = Je * aldd * cb**2 + H * bed * cb - q1
    res_b = Je * bedd - H * ald * cb - q2
    return PrintedEquations("(9)-(11)", res_a, res_b)


def derived_equations() -> PrintedEquations:
    """The derived residuals :math:`M\\ddot q - F` with :math:`\\dot{\\boldsymbol\\omega}_0 = 0`
    and :math:`\\omega_{0x} = -k`, :math:`\\omega_{0y} = b`, :math:`\\omega_{0z} = a`."""
    res = dv.derive().residuals
    reps = {dv.dw0x: 0, dv.dw0y: 0, dv.dw0z: 0, dv.w0x: -k, dv.w0y: b, dv.w0z: a}
    return PrintedEquations("derived", res[0].subs(reps), res[1].subs(reps))


# --- canonical form ---------------------------------------------------------------------

_SA, _CA, _SB, _CB = sp.symbols("S_alpha C_alpha S_beta C_beta")
_GENS = (Je, H, ml, g, a0x, a0y, a0z, a, b, k, ald, bed, aldd, bedd, _SA, _CA, _SB, _CB)


def _reduce(poly: dict[tuple[int, ...], Any], s_index: int, c_index: int) -> dict:
    """Reduce a polynomial (exponent dict) modulo :math:`S^2 + C^2 - 1` (S to degree ≤ 1)."""
    out: dict[tuple[int, ...], Any] = {}
    for exps, coeff in poly.items():
        n = exps[s_index]
        base = list(exps)
        base[s_index] = n % 2
        # S^n = S^(n mod 2) (1 - C^2)^(n // 2), expanded binomially.
        m = n // 2
        for j in range(m + 1):
            e = list(base)
            e[c_index] += 2 * j
            key = tuple(e)
            out[key] = out.get(key, 0) + coeff * sp.binomial(m, j) * (-1) ** j
    return {e: cf for e, cf in out.items() if cf != 0}


def canonical(expr: sp.Expr) -> dict[tuple[int, ...], sp.Rational]:
    """Canonical monomial form of an expression in the shorthand (see the module notes)."""
    e = expr.subs({c: b * sp.cos(al) + k * sp.sin(al), d: b * sp.sin(al) - k * sp.cos(al)})
    e = sp.expand(sp.expand_trig(sp.expand(e)))
    e = e.subs({sp.sin(al): _SA, sp.cos(al): _CA, sp.sin(be): _SB, sp.cos(be): _CB})
    poly = sp.Poly(sp.expand(e), *_GENS).as_dict()
    i = {s: n for n, s in enumerate(_GENS)}
    poly = _reduce(poly, i[_SA], i[_CA])
    poly = _reduce(poly, i[_SB], i[_CB])
    return {e: sp.Rational(cf) for e, cf in poly.items()}


def _from_canonical(poly: dict[tuple[int, ...], Any]) -> sp.Expr:
    back = {_SA: sp.sin(al), _CA: sp.cos(al), _SB: sp.sin(be), _CB: sp.cos(be)}
    expr = sp.Add(
        *(cf * sp.Mul(*(g_**n for g_, n in zip(_GENS, e, strict=True))) for e, cf in poly.items())
    )
    return expr.subs(back)


# --- the basis of named structures ------------------------------------------------------


@dataclass(frozen=True)
class Structure:
    """One named term of an equation: a text label and its SymPy form (shorthand)."""

    name: str
    expr: sp.Expr


def _basis() -> dict[str, tuple[Structure, ...]]:
    cb, sb, s2b, c2b = sp.cos(be), sp.sin(be), sp.sin(2 * be), sp.cos(2 * be)
    azimuth = (
        Structure("J_e*alpha_ddot*cos(beta)^2", Je * aldd * cb**2),
        Structure("J_e*(alpha_dot + a)*beta_dot*sin(2 beta)", Je * (ald + a) * bed * s2b),
        Structure("J_e*c*beta_dot*cos(beta)^2", Je * c * bed * cb**2),
        Structure("J_e*a*d*sin(2 beta)", Je * a * d * s2b),
        Structure(
            "J_e*(b^2 - k^2)*sin(2 alpha)*cos(beta)^2", Je * (b**2 - k**2) * sp.sin(2 * al) * cb**2
        ),
        Structure("J_e*b*k*cos(2 alpha)*cos(beta)^2", Je * b * k * sp.cos(2 * al) * cb**2),
        Structure("H*beta_dot*cos(beta)", H * bed * cb),
        Structure("H*d*cos(beta)", H * d * cb),
        Structure(
            "m*l*(a0x*cos(alpha) + a0y*sin(alpha))*sin(beta)",
            ml * (a0x * sp.cos(al) + a0y * sp.sin(al)) * sb,
        ),
    )
    elevation = (
        Structure("J_e*beta_ddot", Je * bedd),
        Structure("J_e*alpha_dot*c", Je * ald * c),
        Structure("J_e*((a + alpha_dot)^2 - c^2)*sin(2 beta)", Je * ((a + ald) ** 2 - c**2) * s2b),
        Structure("J_e*c*(a + alpha_dot)*cos(2 beta)", Je * c * (a + ald) * c2b),
        Structure("H*alpha_dot*cos(beta)", H * ald * cb),
        Structure("H*(a*cos(beta) - c*sin(beta))", H * (a * cb - c * sb)),
        Structure(
            "m*l*(a0x*sin(alpha) - a0y*cos(alpha))*cos(beta)",
            ml * (a0x * sp.sin(al) - a0y * sp.cos(al)) * cb,
        ),
        Structure("m*l*(a0z + g)*sin(beta)", ml * (a0z + g) * sb),
    )
    return {"alpha": azimuth, "beta": elevation}


def decompose(
    expr: sp.Expr, basis: tuple[Structure, ...]
) -> tuple[tuple[sp.Rational, ...], sp.Expr]:
    """Exact coefficients of ``expr`` on ``basis`` and the remainder outside it.

    The coefficients minimise the remainder in the canonical monomial form (exact least
    squares in rational arithmetic); when ``expr`` lies in the span they reproduce it and
    the remainder is 0.
    """
    target = canonical(expr)
    cols = [canonical(s.expr) for s in basis]
    monomials = sorted(set(target).union(*cols))
    row = {m: i for i, m in enumerate(monomials)}
    A = sp.zeros(len(monomials), len(basis))
    y = sp.zeros(len(monomials), 1)
    for j, col in enumerate(cols):
        for m, cf in col.items():
            A[row[m], j] = cf
    for m, cf in target.items():
        y[row[m], 0] = cf
    gram = A.T * A
    if gram.rank() != len(basis):
        raise RuntimeError("the structures of the comparison basis are not independent")
    x = gram.LUsolve(A.T * y)
    rest = y - A * x
    remainder = {m: rest[row[m], 0] for m in monomials if rest[row[m], 0] != 0}
    return tuple(sp.Rational(v) for v in x), sp.expand(_from_canonical(remainder))


# --- the comparison ---------------------------------------------------------------------

RPM = 2.0 * math.pi / 60.0


@dataclass(frozen=True)
class PaperExample:
    """The inputs of the paper's numerical example (after eq. 18), SI units.

    Rotor: homogeneous cylinder r = 3 cm, h = 2 cm, m = 0.46 kg at 20 000 rpm,
    :math:`J_0 = \\frac12 m r^2`, :math:`J_e = \\frac14 m(r^2 + h^2/3)`; offset l = 0.1 mm;
    :math:`\\omega = 7.3\\cdot10^{-5}` rad/s, R = 6300 km, g = 9.81 m/s²; φ = 60°,
    K = 30°, v = 100 km/h; base acceleration (1, 1, 0) m/s² (east, north, up).
    """

    radius: float = 0.03
    height: float = 0.02
    mass: float = 0.46
    spin_rate: float = 20000.0 * RPM
    offset: float = 1e-4
    earth_rate: float = 7.3e-5
    earth_radius: float = 6.3e6
    gravity: float = 9.81
    latitude: float = math.radians(60.0)
    course: float = math.radians(30.0)
    speed: float = 100.0 / 3.6
    acceleration: tuple[float, float, float] = (1.0, 1.0, 0.0)

    def __post_init__(self) -> None:
        for name in ("radius", "height", "mass", "earth_rate", "earth_radius", "gravity"):
            positive(f"example.{name}", getattr(self, name))
        non_negative("example.offset", self.offset)
        for name in ("spin_rate", "latitude", "course", "speed"):
            finite(f"example.{name}", getattr(self, name))
        if len(self.acceleration) != 3:
            raise InputError(
                "example.acceleration must have 3 components (east, north, up); "
                f"got {len(self.acceleration)}"
            )
        for i, x in enumerate(self.acceleration):
            finite(f"example.acceleration[{i}]", x)

    @property
    def je(self) -> float:
        return 0.25 * self.mass * (self.radius**2 + self.height**2 / 3.0)

    @property
    def h(self) -> float:
        return 0.5 * self.mass * self.radius**2 * self.spin_rate

    @property
    def ml(self) -> float:
        return self.mass * self.offset

    def values(self) -> dict[sp.Symbol, float]:
        """Numbers for the parameter symbols (physical and shorthand, state excluded)."""
        out = {
            Je: self.je,
            H: self.h,
            ml: self.ml,
            g: self.gravity,
            a0x: self.acceleration[0],
            a0y: self.acceleration[1],
            a0z: self.acceleration[2],
            omega: self.earth_rate,
            R: self.earth_radius,
            v: self.speed,
            K: self.course,
            phi: self.latitude,
        }
        for sym in (a, b, k):
            out[sym] = float(shorthand_definitions()[sym].subs(out))
        return out


@dataclass(frozen=True)
class ExampleState:
    """A state at which term sizes are evaluated: angles in rad, rates in rad/s."""

    name: str
    alpha: float
    beta: float
    alpha_rate: float
    beta_rate: float


#: The paper's start (α0 = β0 = 0 at rest), a nutation at that position, and a nutation
#: displaced by the order of the steady speed error and tilt (where the terms in
#: sin 2α and sin 2β no longer vanish).
DEFAULT_STATES = (
    ExampleState("rest at alpha = beta = 0", 0.0, 0.0, 0.0, 0.0),
    ExampleState("nutation at alpha = beta = 0", 0.0, 0.0, 0.01, 0.01),
    ExampleState("nutation at alpha = 0.1, beta = 0.05", 0.1, 0.05, 0.01, 0.01),
)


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
    basis = _basis()[row]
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

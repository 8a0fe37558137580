"""The paper's printed equations of motion, typed as printed, and its numerical example.

Levchuk & Tsidylo print the equations of motion in full as eq. (6) and in their
shorthand :math:`a, b, c, d, k` as eq. (9) (:func:`equation_6`, :func:`equation_9`,
:func:`shorthand_definitions`); :func:`derived_equations` gives ours in the same
variables.  :func:`canonical` writes an expression in the shorthand as reduced monomials
and :func:`decompose` resolves it on the named terms the paper writes the equations in;
:class:`PaperExample` holds the inputs of the paper's numerical example.  The comparison
itself is :func:`gyrocompass.equations.paper.compare_with_paper`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import sympy as sp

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


def named_terms() -> dict[str, tuple[Structure, ...]]:
    """The named terms of eq. (6) for each equation (``"alpha"``, ``"beta"``), in the
    shorthand: the basis :func:`decompose` resolves a residual on."""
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

"""The first approximation of the paper's successive approximations (eqs. 12–21).

The reduced equations of motion :math:`r(q, \\dot q, \\ddot q) = M(q)\\ddot q - F(q,
\\dot q) = 0` of :func:`gyrocompass.equations.derivation.derive` (steady base,
:math:`\\dot{\\boldsymbol\\omega}_0 = 0`) are expanded about a *reference motion*
:math:`q = q_0 + \\dot q_r t`, :math:`q_0 = (\\alpha_0, \\beta_0)`, as in the paper's
eqs. (12)–(14):

.. math::

    \\alpha = \\alpha_0 + \\dot\\alpha_r t + \\alpha_1 + \\alpha_2 + \\dots,\\qquad
    \\beta = \\beta_0 + \\dot\\beta_r t + \\beta_1 + \\beta_2 + \\dots

Collecting powers of the small quantities :math:`y = (\\alpha_1, \\beta_1,
\\dot\\alpha_1, \\dot\\beta_1, \\ddot\\alpha_1, \\ddot\\beta_1)` gives

.. math::

    r = r_0 + \\underbrace{M_0\\ddot q_1 + C\\dot q_1 + K q_1}_{\\text{eq. (15)}}
        + N_2(y) + O(y^3),

with the zeroth-order residual :math:`r_0` (a constant torque), the linear operator of
the first approximation (15) and the quadratic terms :math:`N_2` that drive the second
approximation (22)–(23) (:mod:`gyrocompass.analysis.averaging`).

Two expansions are offered:

* ``corrected=False`` -- the paper's: about rest, :math:`\\dot q_r = 0`, and the
  zeroth-order torque :math:`r_0` left out, so that (15) is homogeneous.  At an initial
  state that is not an equilibrium :math:`r_0` is not small: it makes the spin axis
  precess at :math:`\\dot q \\approx -C^{-1} r_0` (for the paper's example about
  :math:`3.9\\cdot10^{-5}` rad/s in azimuth), which the homogeneous (15) misses.
* ``corrected=True`` -- about the steady precession :math:`\\dot q_r` that balances
  :math:`r_0` exactly, :math:`r(q_0, \\dot q_r, 0) = 0`.  The precession is the
  particular solution of the constant torque, and expanding about it also puts the
  precession rates into the coefficients, where they are of the same order as the base
  rates the paper keeps.

Everything symbolic is derived here from the equations of motion, never typed in; the
paper's printed expressions are in :mod:`gyrocompass.analysis.paper_formulas`.
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from functools import cache
from typing import Any, Literal

import numpy as np
import scipy.linalg as sla
import sympy as sp
from numpy.typing import ArrayLike, NDArray

from gyrocompass.analysis._linearise import Conditions as FrozenConditions
from gyrocompass.equations import derivation as dv
from gyrocompass.model import InputError, Scenario

# ---------------------------------------------------------------------------------------
# Symbols
# ---------------------------------------------------------------------------------------

#: Expansion point (the initial angles).
alpha_0, beta_0 = sp.symbols("alpha_0 beta_0", real=True)
#: Rates of the reference motion (zero for the paper's expansion).
alpha_rate_ref, beta_rate_ref = sp.symbols("alphadot_r betadot_r", real=True)
#: Initial rates of eq. (7).
alpha_rate_0, beta_rate_0 = sp.symbols("alphadot_0 betadot_0", real=True)
#: The small quantities of the first approximation.
alpha_1, beta_1 = sp.symbols("alpha_1 beta_1", real=True)
alpha_1_dot, beta_1_dot = sp.symbols("alphadot_1 betadot_1", real=True)
alpha_1_ddot, beta_1_ddot = sp.symbols("alphaddot_1 betaddot_1", real=True)
SMALL = (alpha_1, beta_1, alpha_1_dot, beta_1_dot, alpha_1_ddot, beta_1_ddot)
#: The eigenvalue of the characteristic equations (16), (17), (24).
lam = sp.Symbol("lambda")
#: The paper's shorthand (eq. 11): for a steady base omega_0 = (-k, b, a).
a, b, c, d, k = sp.symbols("a b c d k", real=True)

#: Order of the numeric parameter vector of every lambdified expression.
PARAMETERS = (
    dv.Je,
    dv.H,
    dv.ml,
    dv.g,
    dv.w0x,
    dv.w0y,
    dv.w0z,
    dv.a0x,
    dv.a0y,
    dv.a0z,
    alpha_0,
    beta_0,
    alpha_rate_ref,
    beta_rate_ref,
)

_EPS = sp.Symbol("epsilon")


# ---------------------------------------------------------------------------------------
# Symbolic expansion
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Expansion:
    """The residuals of the equations of motion expanded about the reference motion.

    :math:`r(q_0 + \\dot q_r t + q_1) = r_0 + M_0\\ddot q_1 + C\\dot q_1 + K q_1 +
    N_2(y) + O(y^3)`; rows are the α and β equations (the paper's order), coefficients
    are expressions in :data:`PARAMETERS`.

    Attributes
    ----------
    zeroth
        :math:`r_0` (2×1), N·m: the residual of the reference motion.  Moved to the right
        side it is the constant torque :math:`Q(q_0) = -r_0` that the paper's (15) leaves
        out.
    mass
        :math:`M_0` (2×2), coefficients of :math:`(\\ddot\\alpha_1, \\ddot\\beta_1)`.
    velocity
        :math:`C` (2×2), coefficients of :math:`(\\dot\\alpha_1, \\dot\\beta_1)`.
    stiffness
        :math:`K` (2×2), coefficients of :math:`(\\alpha_1, \\beta_1)`.
    second
        :math:`N_2` (2×1), the terms of second order in :data:`SMALL`.
    """

    zeroth: sp.Matrix
    mass: sp.Matrix
    velocity: sp.Matrix
    stiffness: sp.Matrix
    second: sp.Matrix

    def linear(self) -> sp.Matrix:
        """:math:`M_0\\ddot q_1 + C\\dot q_1 + K q_1` (eq. 15 as derived)."""
        q = sp.Matrix([alpha_1, beta_1])
        qd = sp.Matrix([alpha_1_dot, beta_1_dot])
        qdd = sp.Matrix([alpha_1_ddot, beta_1_ddot])
        return self.mass * qdd + self.velocity * qd + self.stiffness * q

    def at_rest(self) -> Expansion:
        """The same expansion with :math:`\\dot q_r = 0` (the paper's)."""
        rest = {alpha_rate_ref: 0, beta_rate_ref: 0}
        return Expansion(
            zeroth=self.zeroth.subs(rest),
            mass=self.mass.subs(rest),
            velocity=self.velocity.subs(rest),
            stiffness=self.stiffness.subs(rest),
            second=self.second.subs(rest),
        )

    def hessians(self) -> tuple[sp.Matrix, sp.Matrix]:
        """:math:`\\partial^2 N_{2,i}/\\partial y^2` (6×6 each): :math:`N_{2,i} =
        \\tfrac12 y^T Q_i y`."""
        return sp.hessian(self.second[0], SMALL), sp.hessian(self.second[1], SMALL)


def steady_residuals() -> sp.Matrix:
    """:math:`r = M\\ddot q - F` of the derived equations with
    :math:`\\dot{\\boldsymbol\\omega}_0 = 0` (the paper's steady base)."""
    eqs = dv.derive()
    return eqs.residuals.subs({dv.dw0x: 0, dv.dw0y: 0, dv.dw0z: 0})


@cache
def expansion() -> Expansion:
    """Expand :func:`steady_residuals` to second order about the reference motion.

    Notes
    -----
    The substitution :math:`\\alpha \\to \\alpha_0 + \\epsilon\\alpha_1`,
    :math:`\\dot\\alpha \\to \\dot\\alpha_r + \\epsilon\\dot\\alpha_1`,
    :math:`\\ddot\\alpha \\to \\epsilon\\ddot\\alpha_1` (and the same for β) is made in
    the exact residuals and the coefficients of :math:`\\epsilon^0, \\epsilon^1,
    \\epsilon^2` are taken by differentiation at :math:`\\epsilon = 0`: the paper's
    Taylor expansion of the trigonometric functions (12)–(14), done exactly.  (The
    time dependence of the reference, :math:`\\dot q_r t`, enters the coefficients at
    the next order and is left out: the expansion is valid while
    :math:`|\\dot q_r| t` is small.)
    """
    sub = {
        dv.alpha: alpha_0 + _EPS * alpha_1,
        dv.beta: beta_0 + _EPS * beta_1,
        dv.alpha_dot: alpha_rate_ref + _EPS * alpha_1_dot,
        dv.beta_dot: beta_rate_ref + _EPS * beta_1_dot,
        dv.alpha_ddot: _EPS * alpha_1_ddot,
        dv.beta_ddot: _EPS * beta_1_ddot,
    }
    zeroth, first, second = [], [], []
    for r in steady_residuals():
        x = r.subs(sub)
        zeroth.append(sp.expand(x.subs(_EPS, 0)))
        first.append(sp.expand(sp.diff(x, _EPS).subs(_EPS, 0)))
        second.append(sp.expand((sp.diff(x, _EPS, 2) / 2).subs(_EPS, 0)))

    def coeffs(vs: Sequence[sp.Symbol]) -> sp.Matrix:
        return sp.Matrix(2, 2, lambda i, j: first[i].coeff(vs[j]))

    return Expansion(
        zeroth=sp.Matrix(zeroth),
        mass=coeffs((alpha_1_ddot, beta_1_ddot)),
        velocity=coeffs((alpha_1_dot, beta_1_dot)),
        stiffness=coeffs((alpha_1, beta_1)),
        second=sp.Matrix(second),
    )


def in_paper_notation(expr: sp.Expr) -> sp.Expr:
    """Write a derived expression in the paper's shorthand :math:`a, c, d`.

    Notes
    -----
    For a steady base eq. (1) gives :math:`\\omega_0 = (-k, b, a)`; with
    :math:`c = b\\cos\\alpha_0 + k\\sin\\alpha_0`, :math:`d = b\\sin\\alpha_0 -
    k\\cos\\alpha_0` the inverse :math:`b = c\\cos\\alpha_0 + d\\sin\\alpha_0`,
    :math:`k = c\\sin\\alpha_0 - d\\cos\\alpha_0` removes :math:`b, k` (so, e.g., the
    paper's :math:`(b^2-k^2)\\cos2\\alpha_0 + 2bk\\sin2\\alpha_0` is :math:`c^2-d^2`).
    """
    e = sp.sympify(expr).subs({dv.w0x: -k, dv.w0y: b, dv.w0z: a})
    e = e.subs(
        {b: c * sp.cos(alpha_0) + d * sp.sin(alpha_0), k: c * sp.sin(alpha_0) - d * sp.cos(alpha_0)}
    )
    # Expanded into monomials of sin, cos (canonical), then regrouped by H, J_e, m l.
    e = sp.expand(sp.expand_trig(e))
    return sp.collect(e, [dv.H, dv.Je, dv.ml], func=sp.trigsimp)


def from_paper_notation(expr: sp.Expr) -> sp.Expr:
    """Replace the shorthand :math:`a, b, c, d, k` by the base rates (eq. 11 with
    :math:`\\omega_0 = (-k, b, a)`), at the expansion point :math:`\\alpha_0`."""
    e = sp.sympify(expr).subs(
        {
            c: b * sp.cos(alpha_0) + k * sp.sin(alpha_0),
            d: b * sp.sin(alpha_0) - k * sp.cos(alpha_0),
        }
    )
    return e.subs({a: dv.w0z, b: dv.w0y, k: -dv.w0x})


# ---------------------------------------------------------------------------------------
# The coefficients of (16) and the characteristic equations, symbolically
# ---------------------------------------------------------------------------------------

COEFFICIENT_NAMES = ("A1", "A2", "A3", "B1", "B2", "B3")


@dataclass(frozen=True)
class FirstApproximationExpressions:
    """Eq. (15) as derived, in the layout of the paper's determinant (16).

    .. math::

        \\begin{vmatrix} J_e\\lambda^2\\cos^2\\beta_0 + A_1 &
        \\lambda(H\\cos\\beta_0 - B_1) - B_2\\\\
        \\lambda(A_2 - H\\cos\\beta_0) - A_3 & J_e\\lambda^2 + B_3\\end{vmatrix} = 0
        \\qquad (16)

    Attributes
    ----------
    coefficients
        ``{"A1": ..., ..., "B3": ...}``: :math:`A_1 = K_{11}`, :math:`B_2 = -K_{12}`,
        :math:`A_3 = -K_{21}`, :math:`B_3 = K_{22}`, :math:`B_1 = H\\cos\\beta_0 -
        C_{12}`, :math:`A_2 = C_{21} + H\\cos\\beta_0`, at rest.
    diagonal_velocity
        :math:`(C_{11}, C_{22})`, the coefficients of :math:`\\dot\\alpha_1` in the α
        equation and of :math:`\\dot\\beta_1` in the β equation, which (16) assumes
        zero; they are zero identically.
    constant_torque
        :math:`Q(q_0) = -r_0` at rest (2×1): the zeroth-order terms the homogeneous
        (15) leaves out.
    characteristic
        :math:`\\det(M_0\\lambda^2 + C\\lambda + K)` as a polynomial in
        :data:`lam`: (16) as derived.
    spun_up
        Its spun-up form (17) as derived: every coefficient but that of
        :math:`\\lambda^4` taken at :math:`J_e \\to 0`, i.e. the terms of relative order
        :math:`J_e\\omega_0/H` and :math:`J_e K/H^2` dropped.
    """

    coefficients: dict[str, sp.Expr]
    diagonal_velocity: tuple[sp.Expr, sp.Expr]
    constant_torque: sp.Matrix
    characteristic: sp.Poly
    spun_up: sp.Poly


@cache
def first_approximation_expressions() -> FirstApproximationExpressions:
    """The derived coefficients :math:`A_1 \\dots B_3` of (16) and the determinants
    (16), (17), symbolically (in :data:`PARAMETERS`; see :func:`in_paper_notation`)."""
    ex = expansion().at_rest()
    Cm, Km = ex.velocity, ex.stiffness
    hc = dv.H * sp.cos(beta_0)
    coeffs = {
        "A1": Km[0, 0],
        "A2": sp.expand(Cm[1, 0] + hc),
        "A3": -Km[1, 0],
        "B1": sp.expand(hc - Cm[0, 1]),
        "B2": -Km[0, 1],
        "B3": Km[1, 1],
    }
    Mm = ex.mass
    # det(M lambda^2 + C lambda + K), coefficient by coefficient (no expansion of the
    # whole determinant).  The odd ones, M11 C22 + C11 M22 and
    # C11 K22 + K11 C22 - C12 K21 - K12 C21, vanish identically: C11 = C22 = 0,
    # C21 = -C12 and K21 = K12 (checked in the test suite), so they are set to zero.
    c4 = sp.expand(Mm[0, 0] * Mm[1, 1])
    c2 = sp.expand(Mm[0, 0] * Km[1, 1] + Km[0, 0] * Mm[1, 1] - Cm[0, 1] * Cm[1, 0])
    c0 = sp.expand(Km[0, 0] * Km[1, 1] - Km[0, 1] * Km[1, 0])
    poly = sp.Poly.from_list([c4, 0, c2, 0, c0], lam)
    spun = sp.Poly.from_list(
        [c4, 0, sp.expand(c2.subs(dv.Je, 0)), 0, sp.expand(c0.subs(dv.Je, 0))], lam
    )
    return FirstApproximationExpressions(
        coefficients=coeffs,
        diagonal_velocity=(Cm[0, 0], Cm[1, 1]),
        constant_torque=-ex.zeroth,
        characteristic=poly,
        spun_up=spun,
    )


# ---------------------------------------------------------------------------------------
# Numbers
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Numeric:
    zeroth: Callable[..., Any]
    mass: Callable[..., Any]
    velocity: Callable[..., Any]
    stiffness: Callable[..., Any]
    hessians: Callable[..., Any]
    coefficients: Callable[..., Any]
    characteristic: Callable[..., Any]
    spun_up: Callable[..., Any]


@cache
def _numeric() -> _Numeric:
    ex = expansion()
    fa = first_approximation_expressions()

    def f(expr: Any) -> Callable[..., Any]:
        return sp.lambdify(PARAMETERS, expr, modules="math")

    q1, q2 = ex.hessians()
    return _Numeric(
        zeroth=f(list(ex.zeroth)),
        mass=f(ex.mass.tolist()),
        velocity=f(ex.velocity.tolist()),
        stiffness=f(ex.stiffness.tolist()),
        hessians=f([q1.tolist(), q2.tolist()]),
        coefficients=f([fa.coefficients[n] for n in COEFFICIENT_NAMES]),
        characteristic=f(fa.characteristic.all_coeffs()),
        spun_up=f(fa.spun_up.all_coeffs()),
    )


@dataclass(frozen=True)
class Conditions(FrozenConditions):
    """The numbers the expansion is evaluated at: the frozen base conditions of
    :class:`gyrocompass.analysis._linearise.Conditions` and the expansion point.

    Attributes
    ----------
    rates
        :math:`\\boldsymbol\\omega_0` (east, north, up), rad/s, at the start of the voyage.
    acceleration
        :math:`\\mathbf a` (east, north, up), m/s², harmonics left out.
    je, h, ml, g
        :math:`J_e` (kg·m²), :math:`H` (N·m·s), :math:`ml` (kg·m), :math:`g` (m/s²).
    steady
        True if the base motion is steady; otherwise the conditions are those at the
        start, frozen (the paper's constant :math:`v, K, \\varphi`).
    alpha, beta
        The expansion point :math:`(\\alpha_0, \\beta_0)`, rad.
    alpha_rate, beta_rate
        The initial rates :math:`(\\dot\\alpha_0, \\dot\\beta_0)` of eq. (7), rad/s.
    """

    alpha: float
    beta: float
    alpha_rate: float
    beta_rate: float

    @classmethod
    def of(cls, scenario: Scenario) -> Conditions:
        """The conditions at the start of ``scenario`` (harmonic accelerations, whose mean
        is zero, and the rate derivatives of turns and speed changes left out), expanded
        about its initial state."""
        frozen = FrozenConditions.of(scenario)
        init = scenario.initial
        return cls(
            **{f.name: getattr(frozen, f.name) for f in fields(FrozenConditions)},
            alpha=init.alpha,
            beta=init.beta,
            alpha_rate=init.alpha_rate,
            beta_rate=init.beta_rate,
        )

    def values(
        self, reference_rates: Sequence[float] | NDArray[np.float64] = (0.0, 0.0)
    ) -> tuple[float, ...]:
        """The parameter vector in the order of :data:`PARAMETERS`."""
        return (
            self.je,
            self.h,
            self.ml,
            self.g,
            *self.rates,
            *self.acceleration,
            self.alpha,
            self.beta,
            float(reference_rates[0]),
            float(reference_rates[1]),
        )


@dataclass(frozen=True)
class Shorthand:
    """The paper's shorthand (eq. 11) at the expansion point, rad/s.

    :math:`a = \\omega_{0z}`, :math:`b = \\omega_{0y}`, :math:`k = -\\omega_{0x}`,
    :math:`c = b\\cos\\alpha_0 + k\\sin\\alpha_0`, :math:`d = b\\sin\\alpha_0 -
    k\\cos\\alpha_0`.
    """

    a: float
    b: float
    c: float
    d: float
    k: float

    @classmethod
    def of(cls, cond: Conditions) -> Shorthand:
        w0x, w0y, w0z = cond.rates
        kk, bb = -w0x, w0y
        ca, sa = math.cos(cond.alpha), math.sin(cond.alpha)
        return cls(a=w0z, b=bb, c=bb * ca + kk * sa, d=bb * sa - kk * ca, k=kk)


@dataclass(frozen=True)
class Coefficients:
    """The coefficients :math:`A_1 \\dots B_3` of the determinant (16): N·m, except
    :math:`A_2, B_1` in N·m·s."""

    A1: float
    A2: float
    A3: float
    B1: float
    B2: float
    B3: float

    def as_dict(self) -> dict[str, float]:
        return {n: getattr(self, n) for n in COEFFICIENT_NAMES}


@dataclass(frozen=True, eq=False)
class Linearisation:
    """The linear operator of the first approximation, :math:`M_0\\ddot q + C\\dot q + Kq`,
    about one reference motion.

    Attributes
    ----------
    point
        :math:`(\\alpha_0, \\beta_0)`, rad.
    reference_rates
        :math:`(\\dot\\alpha_r, \\dot\\beta_r)`, rad/s (zero about rest).
    residual
        :math:`r_0` at the reference, N·m (zero to rounding about the steady precession).
    mass, velocity, stiffness
        :math:`M_0, C, K` (2×2).
    state_matrix
        :math:`A` (4×4) of :math:`\\dot x = Ax`, :math:`x = (\\alpha_1, \\beta_1,
        \\dot\\alpha_1, \\dot\\beta_1)`: :math:`A = \\begin{pmatrix}0 & I\\\\
        -M_0^{-1}K & -M_0^{-1}C\\end{pmatrix}`.
    hessians
        :math:`Q_\\alpha, Q_\\beta` (2×6×6): :math:`N_{2,i} = \\tfrac12 y^TQ_iy`.
    """

    point: tuple[float, float]
    reference_rates: tuple[float, float]
    residual: tuple[float, float]
    mass: NDArray[np.float64]
    velocity: NDArray[np.float64]
    stiffness: NDArray[np.float64]
    state_matrix: NDArray[np.float64]
    hessians: NDArray[np.float64]

    @classmethod
    def at(cls, cond: Conditions, reference_rates: Sequence[float] = (0.0, 0.0)) -> Linearisation:
        num = _numeric()
        p = cond.values(reference_rates)
        mass = np.array(num.mass(*p), dtype=float)
        vel = np.array(num.velocity(*p), dtype=float)
        stiff = np.array(num.stiffness(*p), dtype=float)
        a_mat = np.zeros((4, 4))
        a_mat[0, 2] = a_mat[1, 3] = 1.0
        minv = np.linalg.inv(mass)
        a_mat[2:, :2] = -minv @ stiff
        a_mat[2:, 2:] = -minv @ vel
        r0 = num.zeroth(*p)
        return cls(
            point=(cond.alpha, cond.beta),
            reference_rates=(float(reference_rates[0]), float(reference_rates[1])),
            residual=(float(r0[0]), float(r0[1])),
            mass=mass,
            velocity=vel,
            stiffness=stiff,
            state_matrix=a_mat,
            hessians=np.array(num.hessians(*p), dtype=float),
        )

    def acceleration_rows(self) -> NDArray[np.float64]:
        """:math:`E` (6×4) with :math:`y = Ex` for a solution of the first approximation:
        :math:`\\ddot q_1` taken from the equations themselves."""
        return np.vstack([np.eye(4), self.state_matrix[2:, :]])


def precession_rates(cond: Conditions, *, tolerance: float = 1e-15) -> tuple[float, float]:
    """The steady precession :math:`\\dot q_r` with :math:`r(q_0, \\dot q_r, 0) = 0`.

    Notes
    -----
    Newton's method on the two zeroth-order residuals, whose Jacobian with respect to the
    rates is the velocity matrix :math:`C(\\dot q_r)`; the first step is the gyroscopic
    balance :math:`\\dot q_r \\approx -C^{-1}r_0`, and the :math:`J_e\\dot q^2` terms make
    the rest a small correction.
    """
    num = _numeric()
    q = np.zeros(2)
    scale = abs(cond.h) + cond.je
    for _ in range(20):
        p = cond.values(q)
        r = np.array(num.zeroth(*p), dtype=float)
        step = np.linalg.solve(np.array(num.velocity(*p), dtype=float), r)
        q = q - step
        if (
            np.max(np.abs(step)) <= tolerance * (np.max(np.abs(q)) + 1e-300)
            or np.max(np.abs(r)) <= 1e-18 * scale
        ):
            break
    return float(q[0]), float(q[1])


# ---------------------------------------------------------------------------------------
# Characteristic polynomials and their roots
# ---------------------------------------------------------------------------------------

RootKind = Literal["zero", "real", "imaginary", "complex"]


def classify_root(z: complex, scale: float) -> RootKind:
    """``"zero"``, ``"real"``, ``"imaginary"`` (a pure oscillation) or ``"complex"``.

    ``scale`` is the largest root's modulus: a root below ``1e-12 * scale`` is zero, a
    part below ``1e-9`` of the root's modulus is rounding.
    """
    r = abs(z)
    if r <= 1e-12 * scale:
        return "zero"
    if abs(z.imag) <= 1e-9 * r:
        return "real"
    if abs(z.real) <= 1e-9 * r:
        return "imaginary"
    return "complex"


def _polish(coeffs: Sequence[float], z: complex) -> complex:
    """Newton steps on the polynomial for a root from the companion matrix (recovers the
    small roots to full relative precision)."""
    p = np.poly1d(np.asarray(coeffs, dtype=float))
    dp = p.deriv()
    for _ in range(8):
        f, df = complex(p(z)), complex(dp(z))
        if df == 0:
            break
        step = f / df
        z -= step
        if abs(step) <= 1e-16 * abs(z):
            break
    return z


def polynomial_roots(coeffs: Sequence[float]) -> tuple[complex, ...]:
    """Roots of :math:`\\sum_j c_j\\lambda^{n-j}` (highest power first), computed on a
    rescaled variable and polished by Newton's method; exact zero trailing coefficients
    give exact zero roots."""
    cs = [float(x) for x in coeffs]
    while cs and cs[0] == 0.0:
        cs.pop(0)
    zeros = 0
    while len(cs) > 1 and cs[-1] == 0.0:
        cs.pop()
        zeros += 1
    if len(cs) <= 1:
        return (0j,) * zeros
    n = len(cs) - 1
    # Scale lambda = s*mu so that the leading and trailing terms balance.
    s = abs(cs[-1] / cs[0]) ** (1.0 / n)
    scaled = [cj * s ** (n - j) for j, cj in enumerate(cs)]
    mu = np.roots(scaled)
    found = [_polish(cs, complex(m) * s) for m in mu]
    return (0j,) * zeros + tuple(found)


def _biquadratic_roots(c4: float, c2: float, c0: float) -> tuple[complex, ...]:
    """Closed form for :math:`c_4\\lambda^4 + c_2\\lambda^2 + c_0 = 0`: :math:`\\mu =
    \\lambda^2` from the quadratic, the small root by the cancellation-free formula."""
    disc = c2 * c2 - 4.0 * c4 * c0
    sq = cmath.sqrt(disc)
    # q = -(c2 + sign(c2) sqrt(disc))/2: mu1 = q/c4, mu2 = c0/q.
    sign = 1.0 if c2 >= 0 else -1.0
    q = -0.5 * (c2 + sign * sq)
    mus = [q / c4, (c0 / q) if q != 0 else 0j]
    out: list[complex] = []
    for m in mus:
        r = cmath.sqrt(m)
        out += [r, -r]
    return tuple(out)


def _depressed_cubic_roots(c3: float, c1: float, c0: float) -> tuple[complex, ...]:
    """Closed form for :math:`c_3\\lambda^3 + c_1\\lambda + c_0 = 0` (the paper's (17)
    after its zero root), trigonometric/hyperbolic Cardano without cancellation."""
    p, q = c1 / c3, c0 / c3
    if p > 0:
        t = (
            -2.0
            * math.sqrt(p / 3.0)
            * math.sinh(math.asinh(1.5 * q / p * math.sqrt(3.0 / p)) / 3.0)
        )
    elif p < 0:
        arg = 1.5 * q / p * math.sqrt(-3.0 / p)
        if abs(arg) <= 1.0:
            base = 2.0 * math.sqrt(-p / 3.0)
            phi = math.acos(arg) / 3.0
            return tuple(complex(base * math.cos(phi - 2.0 * math.pi * j / 3.0)) for j in range(3))
        t = (
            -2.0
            * math.copysign(1.0, q)
            * math.sqrt(-p / 3.0)
            * math.cosh(math.acosh(abs(arg)) / 3.0)
        )
    else:
        t = -math.copysign(abs(q) ** (1.0 / 3.0), q)
    # The other two: lambda^2 + t lambda + (t^2 + p) = 0.
    disc = cmath.sqrt(t * t - 4.0 * (t * t + p))
    return (complex(t), (-t + disc) / 2.0, (-t - disc) / 2.0)


@dataclass(frozen=True)
class Characteristic:
    """A characteristic polynomial in :math:`\\lambda` and its roots.

    Attributes
    ----------
    coefficients
        :math:`(c_4, c_3, c_2, c_1, c_0)` of :math:`c_4\\lambda^4 + \\dots + c_0`, highest
        power first (units: N²·m²·s⁴ for :math:`c_4` down to N²·m² for :math:`c_0`).
    roots
        The roots, 1/s: the closed form where the structure allows it, else
        ``numeric_roots``; sorted with the nutation pair first (largest
        :math:`|\\operatorname{Im}\\lambda|`, positive imaginary part first).
    numeric_roots
        The roots by the companion matrix of the rescaled polynomial, polished with
        Newton's method, in the same order.
    closed_form_roots
        The roots in closed form (``None`` when the polynomial has no structure that
        gives one).
    form
        ``"biquadratic"`` (only even powers: the derived (16), (17), (24)),
        ``"zero root and cubic"`` (:math:`c_3 = c_0 = 0`: the paper's printed (17)) or
        ``"general"``.
    kinds
        :func:`classify_root` of each root.
    nutation_frequency
        :math:`\\omega_0 = \\max|\\operatorname{Im}\\lambda|`, rad/s.
    nutation_damping
        :math:`p = -\\operatorname{Re}\\lambda` of that root, 1/s (the paper writes the
        nutation pair as :math:`-p \\pm i\\omega_0`).
    """

    coefficients: tuple[float, ...]
    roots: tuple[complex, ...]
    numeric_roots: tuple[complex, ...]
    closed_form_roots: tuple[complex, ...] | None
    form: str
    kinds: tuple[RootKind, ...]
    nutation_frequency: float
    nutation_damping: float

    @property
    def nutation_frequency_hz(self) -> float:
        """:math:`\\omega_0/2\\pi`, Hz."""
        return self.nutation_frequency / (2.0 * math.pi)

    @property
    def slow_roots(self) -> tuple[complex, ...]:
        """The roots other than the nutation pair (the north-seeking or zero roots)."""
        return self.roots[2:]

    @classmethod
    def of(cls, coeffs: Sequence[float], *, structure: str | None = None) -> Characteristic:
        """The roots of the quartic ``coeffs`` (highest first).

        ``structure="biquadratic"`` asserts (from the symbolic form) that the odd
        coefficients vanish; they are then taken as exactly zero.
        """
        cs = [float(x) for x in coeffs]
        while len(cs) < 5:
            cs.insert(0, 0.0)
        if structure == "biquadratic":
            cs[1] = cs[3] = 0.0
        if cs[1] == 0.0 and cs[3] == 0.0 and cs[0] != 0.0:
            form = "biquadratic"
            closed: tuple[complex, ...] | None = _biquadratic_roots(cs[0], cs[2], cs[4])
        elif cs[4] == 0.0 and cs[1] == 0.0 and cs[0] != 0.0:
            form = "zero root and cubic"
            closed = (0j, *_depressed_cubic_roots(cs[0], cs[2], cs[3]))
        else:
            form = "general"
            closed = None
        numeric = _sort_roots(polynomial_roots(cs))
        if closed is not None:
            closed = _sort_roots(closed)
        roots = numeric if closed is None else closed
        scale = max((abs(z) for z in roots), default=0.0)
        kinds = tuple(classify_root(z, scale) for z in roots)
        nut = roots[0] if roots else 0j
        return cls(
            coefficients=tuple(cs),
            roots=roots,
            numeric_roots=numeric,
            closed_form_roots=closed,
            form=form,
            kinds=kinds,
            nutation_frequency=abs(nut.imag),
            nutation_damping=-nut.real,
        )

    def as_pairs(self) -> list[list[float]]:
        """Roots as ``[[re, im], ...]`` (for JSON)."""
        return [[z.real, z.imag] for z in self.roots]


def _sort_roots(roots: Sequence[complex]) -> tuple[complex, ...]:
    """Nutation pair first (largest :math:`|\\operatorname{Im}|`, positive imaginary part
    first), then by decreasing modulus, then by real part."""
    return tuple(sorted(roots, key=lambda z: (-round(abs(z.imag), 9), -z.imag, -abs(z), -z.real)))


def quadratic_eigenvalues(
    mass: NDArray[np.float64], velocity: NDArray[np.float64], stiffness: NDArray[np.float64]
) -> tuple[complex, ...]:
    """Roots of :math:`\\det(M\\lambda^2 + C\\lambda + K) = 0` as the eigenvalues of the
    4×4 state matrix (well conditioned for multi-scale roots)."""
    a_mat = np.zeros((4, 4))
    a_mat[0, 2] = a_mat[1, 3] = 1.0
    minv = np.linalg.inv(mass)
    a_mat[2:, :2] = -minv @ stiffness
    a_mat[2:, 2:] = -minv @ velocity
    return _sort_roots([complex(z) for z in np.linalg.eigvals(a_mat)])


def determinant_coefficients(
    mass: NDArray[np.float64], velocity: NDArray[np.float64], stiffness: NDArray[np.float64]
) -> tuple[float, float, float, float, float]:
    """Coefficients of :math:`\\det(M\\lambda^2 + C\\lambda + K)`, highest power first."""
    m, cm, km = mass, velocity, stiffness
    p = [np.poly1d([m[i, j], cm[i, j], km[i, j]]) for i in range(2) for j in range(2)]
    det = p[0] * p[3] - p[1] * p[2]
    cs = list(det.coeffs)
    while len(cs) < 5:
        cs.insert(0, 0.0)
    return tuple(float(x) for x in cs[-5:])  # type: ignore[return-value]


# ---------------------------------------------------------------------------------------
# Solutions of the first approximation
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ApproximateMotion:
    """An approximate solution sampled at times ``t``: total angles and rates.

    Attributes
    ----------
    t
        Times, s.
    alpha, beta
        :math:`\\alpha(t), \\beta(t)`, rad.
    alpha_rate, beta_rate
        Their rates, rad/s.
    """

    t: NDArray[np.float64]
    alpha: NDArray[np.float64]
    beta: NDArray[np.float64]
    alpha_rate: NDArray[np.float64]
    beta_rate: NDArray[np.float64]

    def states(self) -> NDArray[np.float64]:
        """``(n, 4)`` array of (α, β, α̇, β̇)."""
        return np.column_stack([self.alpha, self.beta, self.alpha_rate, self.beta_rate])


def times(t: ArrayLike, name: str = "t") -> NDArray[np.float64]:
    """``t`` as a 1-D float array of finite, non-negative, non-decreasing times."""
    tt = np.atleast_1d(np.asarray(t, dtype=float))
    if tt.ndim != 1 or tt.size == 0:
        raise InputError(f"{name} must be a non-empty 1-D array of times; got shape {tt.shape}")
    if not np.all(np.isfinite(tt)) or tt[0] < 0.0 or np.any(np.diff(tt) < 0.0):
        raise InputError(
            f"{name} must be finite, non-negative and non-decreasing; got values from "
            f"{tt.min():g} s to {tt.max():g} s"
        )
    return tt


def propagate(generator: NDArray[Any], z0: NDArray[Any], t: NDArray[np.float64]) -> NDArray[Any]:
    """:math:`z(t) = e^{Zt}z_0` at the (sorted) times ``t``, shape ``(len(t), n)``.

    Notes
    -----
    Steps from one sample to the next with :math:`e^{Z\\Delta t}` (one matrix exponential
    per distinct step, so a uniform grid costs one): the rounding error grows like the
    square root of the number of steps, far below what the approximations are compared
    at.
    """
    out = np.empty((len(t), len(z0)), dtype=np.result_type(generator, z0))
    cache: dict[float, NDArray[Any]] = {}
    z = np.array(z0)
    prev = 0.0
    for i, ti in enumerate(t):
        dt = float(ti - prev)
        if dt != 0.0:
            key = round(dt, 15)
            phi = cache.get(key)
            if phi is None:
                phi = sla.expm(generator * dt)
                if len(cache) < 64:
                    cache[key] = phi
            z = phi @ z
        out[i] = z
        prev = float(ti)
    return out


@dataclass(frozen=True, eq=False)
class FirstApproximation:
    """The first approximation (eqs. 15–18) of a scenario.

    Attributes
    ----------
    corrected
        False: the paper's homogeneous (15) about rest; True: about the steady
        precession that balances the zeroth-order torque (see the module notes).
    conditions
        The numbers used (instrument, frozen base motion, initial state).
    shorthand
        The paper's :math:`a, b, c, d, k` at :math:`\\alpha_0`.
    coefficients
        :math:`A_1 \\dots B_3` of (16) as derived, at rest (the paper's definition).
    constant_torque
        :math:`Q(q_0) = -r_0` at rest, N·m (α and β equations): the zeroth-order terms
        the paper's (15) leaves out.
    precession_rates
        :math:`(\\dot\\alpha_r, \\dot\\beta_r)`, rad/s: the steady precession that
        balances ``constant_torque`` (computed in both cases).
    characteristic
        (16) as derived at rest, with its roots.
    spun_up
        (17) as derived (see :class:`FirstApproximationExpressions`).
    linearisation
        The operator the solution uses: about rest (``corrected=False``) or about the
        precession.
    operator_characteristic
        The characteristic polynomial of ``linearisation`` (equal to ``characteristic``
        when ``corrected`` is False).
    """

    corrected: bool
    conditions: Conditions
    shorthand: Shorthand
    coefficients: Coefficients
    constant_torque: tuple[float, float]
    precession_rates: tuple[float, float]
    characteristic: Characteristic
    spun_up: Characteristic
    linearisation: Linearisation
    operator_characteristic: Characteristic

    @property
    def nutation_frequency(self) -> float:
        """:math:`\\omega_0` of the operator used, rad/s."""
        return self.operator_characteristic.nutation_frequency

    @property
    def initial_state(self) -> NDArray[np.float64]:
        """:math:`x_1(0) = (0, 0, \\dot\\alpha_0 - \\dot\\alpha_r, \\dot\\beta_0 -
        \\dot\\beta_r)`."""
        ref = self.linearisation.reference_rates
        cond = self.conditions
        return np.array([0.0, 0.0, cond.alpha_rate - ref[0], cond.beta_rate - ref[1]])

    def modal_split(self, x0: ArrayLike | None = None) -> ModalSplit:
        """Split a first-approximation state into its nutation and slow parts."""
        return ModalSplit.of(
            self.linearisation.state_matrix, self.initial_state if x0 is None else x0
        )

    @property
    def centre_offset(self) -> tuple[float, float]:
        """Position of the nutation centre relative to :math:`q_0` at :math:`t = 0`
        (the slow part of :math:`q_1(0)`), rad.  At leading order
        :math:`C^{-1}M_0\\dot q_1(0)`; the paper's :math:`(C_{\\alpha0}, C_{\\beta0})`
        of (21)."""
        s = self.modal_split().slow
        return float(s[0]), float(s[1])

    @property
    def first_order_drift(self) -> tuple[float, float]:
        """Initial rate of the nutation centre, rad/s: the slow part of
        :math:`\\dot q_1(0)`.  At leading order :math:`-C^{-1}KC^{-1}M_0\\dot q_1(0)`:
        the stiffness acting on the centre offset, first order in the initial rates (the
        paper's :math:`C_{\\alpha1} = 0` drops it)."""
        s = self.modal_split().slow
        return float(s[2]), float(s[3])

    def evaluate(self, t: ArrayLike) -> ApproximateMotion:
        """:math:`q = q_0 + \\dot q_r t + q_1(t)` at times ``t`` (s, from 0).

        Notes
        -----
        About rest :math:`x_1(t) = e^{At}x_1(0)`.  About the precession the reference
        :math:`q_0 + \\dot q_r t` leaves the residual :math:`r = K\\dot q_r t + O(t^2)`
        (the coefficients change as the axis moves); that ramp is kept as a forcing,
        :math:`\\dot x_1 = Ax_1 - B K\\dot q_r t`, so that the slow evolution of the
        precession itself is followed to first order.
        """
        tt = times(t)
        lin = self.linearisation
        ref = lin.reference_rates
        if self.corrected:
            gen = np.zeros((6, 6))
            gen[:4, :4] = lin.state_matrix
            gen[2:4, 4] = -np.linalg.solve(lin.mass, lin.stiffness @ np.array(ref))
            gen[4, 5] = 1.0
            x = propagate(gen, np.concatenate([self.initial_state, [0.0, 1.0]]), tt)[:, :4]
        else:
            x = propagate(lin.state_matrix, self.initial_state, tt)
        cond = self.conditions
        return ApproximateMotion(
            t=tt,
            alpha=cond.alpha + ref[0] * tt + x[:, 0],
            beta=cond.beta + ref[1] * tt + x[:, 1],
            alpha_rate=ref[0] + x[:, 2],
            beta_rate=ref[1] + x[:, 3],
        )


@dataclass(frozen=True, eq=False)
class ModalSplit:
    """A state of the first approximation split into nutation and slow parts.

    Attributes
    ----------
    nutation_root
        The nutation eigenvalue :math:`\\lambda_n` (positive imaginary part).
    nutation
        :math:`z` (complex 4-vector): the nutation part is
        :math:`z e^{\\lambda_n t} + \\bar z e^{\\bar\\lambda_n t}`.
    slow
        The slow part at :math:`t = 0` (real 4-vector): positions and rates of the
        nutation centre.
    projector
        :math:`P_s` (4×4), the spectral projector on the slow invariant subspace.
    """

    nutation_root: complex
    nutation: NDArray[np.complex128]
    slow: NDArray[np.float64]
    projector: NDArray[np.float64]

    @classmethod
    def of(cls, state_matrix: NDArray[np.float64], x0: ArrayLike) -> ModalSplit:
        x = np.asarray(x0, dtype=float)
        lam_all, left, right = sla.eig(state_matrix, left=True, right=True)
        i = int(np.argmax(lam_all.imag))
        v, w = right[:, i], left[:, i]
        # The nutation pair is simple and far from the slow roots: its projector is
        # well conditioned even when the slow pair is (nearly) degenerate.
        pf = np.outer(v, w.conj()) / (w.conj() @ v)
        proj_fast = (pf + pf.conj()).real
        ps = np.eye(4) - proj_fast
        z = v * ((w.conj() @ x) / (w.conj() @ v))
        return cls(
            nutation_root=complex(lam_all[i]),
            nutation=z,
            slow=(ps @ x).real,
            projector=ps,
        )


def first_approximation(scenario: Scenario, *, corrected: bool = False) -> FirstApproximation:
    """The first approximation of ``scenario`` (eqs. 12–18).

    Parameters
    ----------
    scenario
        Instrument, base motion (frozen at the start of the voyage) and initial state
        :math:`(\\alpha_0, \\beta_0, \\dot\\alpha_0, \\dot\\beta_0)` of eq. (7).
    corrected
        False: the paper's homogeneous (15) about rest.  True: about the steady
        precession that balances the zeroth-order torque.

    Returns
    -------
    FirstApproximation

    Notes
    -----
    With :math:`x = (\\alpha_1, \\beta_1, \\dot\\alpha_1, \\dot\\beta_1)`,
    :math:`x(0) = (0, 0, \\dot q_0 - \\dot q_r)` and :math:`\\dot x = Ax`,

    .. math::

        J_e\\cos^2\\beta_0\\,\\ddot\\alpha_1 + (H\\cos\\beta_0 - B_1)\\dot\\beta_1
        + A_1\\alpha_1 - B_2\\beta_1 = 0,\\qquad
        J_e\\ddot\\beta_1 + (A_2 - H\\cos\\beta_0)\\dot\\alpha_1 - A_3\\alpha_1
        + B_3\\beta_1 = 0 \\qquad (15)

    (about rest; about the precession the same layout with the coefficients there).
    The derived coefficients satisfy :math:`A_2 = B_1` and :math:`A_3 = B_2`
    identically (a skew gyroscopic and a symmetric stiffness matrix, as for any
    conservative system in a steadily turning frame), so (16) is biquadratic.
    """
    cond = Conditions.of(scenario)
    num = _numeric()
    p_rest = cond.values()
    coeffs = Coefficients(*(float(x) for x in num.coefficients(*p_rest)))
    characteristic = Characteristic.of(num.characteristic(*p_rest), structure="biquadratic")
    spun_up = Characteristic.of(num.spun_up(*p_rest), structure="biquadratic")
    r0 = num.zeroth(*p_rest)
    prec = precession_rates(cond)
    lin = Linearisation.at(cond, prec if corrected else (0.0, 0.0))
    if corrected:
        op_char = Characteristic.of(determinant_coefficients(lin.mass, lin.velocity, lin.stiffness))
    else:
        op_char = characteristic
    return FirstApproximation(
        corrected=corrected,
        conditions=cond,
        shorthand=Shorthand.of(cond),
        coefficients=coeffs,
        constant_torque=(-float(r0[0]), -float(r0[1])),
        precession_rates=prec,
        characteristic=characteristic,
        spun_up=spun_up,
        linearisation=lin,
        operator_characteristic=op_char,
    )


# ---------------------------------------------------------------------------------------
# The closed form (19)-(21)
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ClosedForm:
    """The closed form (19)–(21) of the first approximation for a spun-up rotor.

    .. math::

        \\alpha_1 = C_{\\alpha0} + C_{\\alpha1}t + A_{\\alpha1}\\sin(\\omega_0t +
        \\delta_{\\alpha1}),\\qquad
        \\beta_1 = C_{\\beta0} - A_{\\beta1}\\cos(\\omega_0t + \\delta_{\\beta1})

    Attributes
    ----------
    gyroscopic
        :math:`h = H\\cos\\beta_0 - B_1`, N·m·s, the derived coefficient of
        :math:`\\dot\\beta_1` in the α equation (:math:`-h` is that of
        :math:`\\dot\\alpha_1` in the β equation).
    omega
        :math:`\\omega_0 = |h|/(J_e\\cos\\beta_0)`, rad/s.
    C_alpha0, C_beta0
        The nutation centre, rad: :math:`C_{\\alpha0} = -(J_e/h)\\dot\\beta_0`,
        :math:`C_{\\beta0} = (J_e\\cos^2\\beta_0/h)\\dot\\alpha_0`.
    C_alpha1
        0: no drift when the stiffness is neglected.
    A_alpha1, A_beta1
        Amplitudes, rad: :math:`\\sqrt{\\dot\\alpha_0^2 + (J_e\\omega_0\\dot\\beta_0/h)^2}
        /\\omega_0` and :math:`\\sqrt{(J_e\\omega_0\\cos^2\\beta_0\\,\\dot\\alpha_0/h)^2
        + \\dot\\beta_0^2}/\\omega_0`.
    delta_alpha1, delta_beta1
        Phases, rad, by the two-argument arctangent (the paper's
        :math:`\\arctan(\\dot\\beta_0/\\dot\\alpha_0)` is right only for
        :math:`\\dot\\alpha_0 > 0`).
    alpha_0, beta_0
        The expansion point, rad.
    """

    gyroscopic: float
    omega: float
    C_alpha0: float
    C_beta0: float
    C_alpha1: float
    A_alpha1: float
    A_beta1: float
    delta_alpha1: float
    delta_beta1: float
    alpha_0: float
    beta_0: float

    def evaluate(self, t: ArrayLike) -> ApproximateMotion:
        """:math:`\\alpha_0 + \\alpha_1`, :math:`\\beta_0 + \\beta_1` and rates, eqs.
        (19)–(21)."""
        tt = times(t)
        pa = self.omega * tt + self.delta_alpha1
        pb = self.omega * tt + self.delta_beta1
        return ApproximateMotion(
            t=tt,
            alpha=self.alpha_0 + self.C_alpha0 + self.C_alpha1 * tt + self.A_alpha1 * np.sin(pa),
            beta=self.beta_0 + self.C_beta0 - self.A_beta1 * np.cos(pb),
            alpha_rate=self.C_alpha1 + self.omega * self.A_alpha1 * np.cos(pa),
            beta_rate=self.omega * self.A_beta1 * np.sin(pb),
        )


def closed_form(scenario: Scenario) -> ClosedForm:
    """The closed form (19)–(21) with its constants computed from the initial rates.

    Notes
    -----
    Neglecting the stiffness terms (:math:`A_1, A_3, B_2, B_3`: relative order
    :math:`K/(H\\omega_0)`) the first approximation is
    :math:`J_e\\cos^2\\beta_0\\ddot\\alpha_1 + h\\dot\\beta_1 = 0`,
    :math:`J_e\\ddot\\beta_1 - h\\dot\\alpha_1 = 0`, whose solution with
    :math:`q_1(0) = 0`, :math:`\\dot q_1(0) = (\\dot\\alpha_0, \\dot\\beta_0)` is

    .. math::

        \\alpha_1 = \\frac{\\dot\\alpha_0}{\\omega_0}\\sin\\omega_0t
        + \\frac{J_e}{h}\\dot\\beta_0(\\cos\\omega_0t - 1),\\qquad
        \\beta_1 = \\frac{\\dot\\beta_0}{\\omega_0}\\sin\\omega_0t
        - \\frac{J_e\\cos^2\\beta_0}{h}\\dot\\alpha_0(\\cos\\omega_0t - 1),

    :math:`\\omega_0 = |h|/(J_e\\cos\\beta_0)`.  At :math:`\\beta_0 = 0` this is the
    paper's (21) with :math:`2.75\\cdot10^{-4} = J_e/h \\approx J_e/H` and
    :math:`\\delta = \\operatorname{atan2}(\\dot\\beta_0, \\dot\\alpha_0)`.
    """
    cond = Conditions.of(scenario)
    lin = Linearisation.at(cond)
    je_c2, je = float(lin.mass[0, 0]), float(lin.mass[1, 1])
    h = float(lin.velocity[0, 1])
    if h == 0.0:
        raise InputError(
            "closed_form needs a non-zero gyroscopic coefficient H cos(beta0) - B1; got 0"
        )
    cos2 = je_c2 / je
    omega = abs(h) / (je * math.sqrt(cos2))
    ad, bd = cond.alpha_rate, cond.beta_rate
    # sin-coefficients (ad/w, bd/w) and cos-coefficients (Je bd/h, -Je cos^2 ad/h).
    pa, qa = ad / omega, je * bd / h
    pb, qb = bd / omega, -je_c2 * ad / h
    return ClosedForm(
        gyroscopic=h,
        omega=omega,
        C_alpha0=-qa,
        C_beta0=-qb,
        C_alpha1=0.0,
        A_alpha1=math.hypot(pa, qa),
        A_beta1=math.hypot(pb, qb),
        delta_alpha1=math.atan2(qa, pa),
        # beta_1 = C_beta0 - A cos(wt + delta): A cos(delta) = -qb, A sin(delta) = pb.
        delta_beta1=math.atan2(pb, -qb),
        alpha_0=cond.alpha,
        beta_0=cond.beta,
    )

"""The symbolic side of the successive approximations (eqs. 12–24): the expansion of the
equations of motion, the coefficients and determinants of (16), (17), (24), and the means
over the nutation behind the averaged drift.

The reduced equations of motion :math:`r(q, \\dot q, \\ddot q) = M(q)\\ddot q - F(q,
\\dot q) = 0` of :func:`gyrocompass.equations.derivation.derive` (steady base,
:math:`\\dot{\\boldsymbol\\omega}_0 = 0`) are expanded about a reference motion
(see :mod:`gyrocompass.analysis.approximation`).  Everything here is derived from the
equations of motion, never typed in; the paper's printed expressions are in
:mod:`gyrocompass.analysis.approximation.symbolic.printed_expressions`.

This is the only part of the method that needs SymPy.  The numbers the approximations
use are evaluated by :mod:`gyrocompass.analysis.approximation._generated`, written from these
expressions by :mod:`gyrocompass.analysis.approximation.symbolic.codegen` (a test regenerates and
compares), so
that a run does not redo the derivation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

import sympy as sp

from gyrocompass.analysis.approximation.first_order import SMALL_NAMES
from gyrocompass.equations import derivation as dv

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
# The second approximation and the averages, symbolically
# ---------------------------------------------------------------------------------------

#: The gyroscopic coefficient :math:`h = H\\cos\\beta_0 - B_1` (coefficient of
#: :math:`\\dot\\beta_1` in the α equation) kept as one symbol in the means.
h = sp.Symbol("h", real=True, nonzero=True)


@dataclass(frozen=True)
class SecondApproximationExpressions:
    """Eqs. (22)–(23) as derived, at rest.

    Attributes
    ----------
    mass, velocity, stiffness
        The operator acting on :math:`(\\alpha_2, \\beta_2)`: the same matrices as in
        (15).
    rhs
        The right-hand sides :math:`f = -N_2` (2×1) in the first-approximation
        quantities :data:`~gyrocompass.analysis.approximation.SMALL`.
    characteristic
        (24) as derived: :math:`\\det(M_0\\lambda^2 + C\\lambda + K)`, the polynomial of
        (16).
    """

    mass: sp.Matrix
    velocity: sp.Matrix
    stiffness: sp.Matrix
    rhs: sp.Matrix
    characteristic: sp.Poly


@cache
def second_approximation_expressions() -> SecondApproximationExpressions:
    """The derived second-approximation system (22)–(23) and its determinant (24)."""
    ex = expansion().at_rest()
    return SecondApproximationExpressions(
        mass=ex.mass,
        velocity=ex.velocity,
        stiffness=ex.stiffness,
        rhs=-ex.second,
        characteristic=first_approximation_expressions().characteristic,
    )


@dataclass(frozen=True)
class MeanProductExpressions:
    """Means over one nutation period of the products of the first approximation of a
    spun-up rotor (the closed form (19)–(21) generalised to any :math:`\\beta_0`).

    Attributes
    ----------
    matrix
        :math:`\\langle y_iy_j\\rangle` (6×6) for :math:`y = (\\alpha_1, \\beta_1,
        \\dot\\alpha_1, \\dot\\beta_1, \\ddot\\alpha_1, \\ddot\\beta_1)`, in
        :math:`J_e, h, \\beta_0` and the initial rates :math:`\\dot\\alpha_0,
        \\dot\\beta_0`.
    """

    matrix: sp.Matrix

    def mean(self, x: str, y: str) -> sp.Expr:
        """:math:`\\langle xy\\rangle` by the names of :data:`SMALL_NAMES`."""
        return self.matrix[SMALL_NAMES.index(x), SMALL_NAMES.index(y)]


@cache
def mean_product_expressions() -> MeanProductExpressions:
    """The means :math:`\\langle\\alpha_1^2\\rangle, \\langle\\dot\\alpha_1\\beta_1\\rangle,
    \\dots` symbolically.

    Notes
    -----
    With the stiffness neglected the first approximation is (see
    :func:`~gyrocompass.analysis.approximation.closed_form`)

    .. math::

        \\alpha_1 = \\frac{\\dot\\alpha_0}{\\omega}\\sin\\omega t
        + \\frac{J_e\\dot\\beta_0}{h}(\\cos\\omega t - 1),\\qquad
        \\beta_1 = \\frac{\\dot\\beta_0}{\\omega}\\sin\\omega t
        - \\frac{J_e\\cos^2\\beta_0\\,\\dot\\alpha_0}{h}(\\cos\\omega t - 1),

    :math:`\\omega^2 = h^2/(J_e^2\\cos^2\\beta_0)`.  Each of the six quantities is
    :math:`x_0 + x_c\\cos\\omega t + x_s\\sin\\omega t`, so
    :math:`\\langle xy\\rangle = x_0y_0 + \\tfrac12(x_cy_c + x_sy_s)`.  At
    :math:`\\beta_0 = 0`, :math:`h = H` these are the paper's means, e.g.
    :math:`\\langle\\alpha_1^2\\rangle = \\tfrac{J_e^2}{2H^2}(\\dot\\alpha_0^2 +
    3\\dot\\beta_0^2)`, :math:`\\langle\\dot\\alpha_1\\beta_1\\rangle =
    -\\tfrac{J_e}{2H}(\\dot\\alpha_0^2 + \\dot\\beta_0^2)`.
    """
    w = sp.Symbol("omega", positive=True)
    je, cb = dv.Je, sp.cos(beta_0)
    ad, bd = alpha_rate_0, beta_rate_0
    qa, qb = je * bd / h, -je * cb**2 * ad / h
    # (constant, cos, sin) of alpha_1, beta_1 and their first two derivatives.
    rows = [
        (-qa, qa, ad / w),
        (-qb, qb, bd / w),
        (0, ad, -w * qa),
        (0, bd, -w * qb),
        (0, -(w**2) * qa, -w * ad),
        (0, -(w**2) * qb, -w * bd),
    ]
    w2 = h**2 / (je**2 * cb**2)

    def mean(i: int, j: int) -> sp.Expr:
        x, y = rows[i], rows[j]
        e = sp.expand(x[0] * y[0] + (x[1] * y[1] + x[2] * y[2]) / 2)
        e = e.subs(w**2, w2).subs(w**4, w2**2)
        return sp.simplify(e)

    return MeanProductExpressions(sp.Matrix(6, 6, mean))


@dataclass(frozen=True)
class AveragedDriftExpressions:
    """The paper's averaged drift, symbolically, with the derived coefficients.

    Attributes
    ----------
    constant_forcing
        :math:`\\langle f\\rangle = -\\tfrac12\\sum_{ij}Q_{ij}\\langle y_iy_j\\rangle`
        (2×1) for the α and β equations, with the means of
        :func:`mean_product_expressions`; in :data:`~gyrocompass.analysis.approximation.PARAMETERS`
        (reference rates zero), the initial rates and :data:`h`.
    alpha_rate, beta_rate
        The gyroscopic balance at rest (the paper's rule):
        :math:`\\langle\\dot\\alpha_2\\rangle = -\\langle f_\\beta\\rangle/h`,
        :math:`\\langle\\dot\\beta_2\\rangle = \\langle f_\\alpha\\rangle/h`, since the
        velocity matrix at rest is :math:`\\begin{pmatrix}0 & h\\\\ -h & 0\\end{pmatrix}`.
    gyroscopic
        The expression :data:`h` stands for, :math:`H\\cos\\beta_0 - B_1`.
    """

    constant_forcing: sp.Matrix
    alpha_rate: sp.Expr
    beta_rate: sp.Expr
    gyroscopic: sp.Expr


@cache
def averaged_drift_expressions() -> AveragedDriftExpressions:
    """The mean drift rates by the paper's rule (constant part of the right-hand sides of
    (22)–(23) over the velocity coefficient), symbolically."""
    ex = expansion().at_rest()
    means = mean_product_expressions().matrix
    forcing = []
    for q in ex.hessians():
        forcing.append(-sum(q[i, j] * means[i, j] for i in range(6) for j in range(6)) / 2)
    f = sp.Matrix([sp.expand(x) for x in forcing])
    return AveragedDriftExpressions(
        constant_forcing=f,
        alpha_rate=-f[1] / h,
        beta_rate=f[0] / h,
        gyroscopic=ex.velocity[0, 1],
    )

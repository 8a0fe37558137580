"""The second approximation (eqs. 22–23), averaging over the nutation, and eq. (24).

The second approximation obeys the operator of the first with the quadratic terms of the
expansion (:class:`~gyrocompass.analysis.approximation.Expansion`) as forcing,

.. math::

    M_0\\ddot q_2 + C\\dot q_2 + Kq_2 = f(t) = -N_2(y_1(t)),\\qquad
    q_2(0) = \\dot q_2(0) = 0, \\qquad (22)\\text{–}(23)

so its characteristic equation (24) is (16) again.  The first approximation
:math:`x_1 = z e^{\\lambda_n t} + \\bar z e^{\\bar\\lambda_n t} + x_s(t)` (nutation
plus the slowly moving nutation centre) makes :math:`f` a sum of a constant part, harmonics
:math:`\\omega_0` (products of nutation and centre) and :math:`2\\omega_0`, and the
combination frequencies with the slow roots.

The mean drift
--------------
The paper averages :math:`f` and divides its constant part by the coefficient of the
velocity term, :math:`(J_ec - H\\cos\\beta_0)\\langle\\dot\\alpha_2\\rangle =
\\langle f_\\beta\\rangle`: the *gyroscopic balance* :math:`C\\langle\\dot q_2\\rangle =
\\langle f\\rangle`.  That is the leading term, but not the whole second-order drift.
Exactly, for the linear operator, the nutation centre
:math:`q_c = q + C^{-1}M_0\\dot q` moves as :math:`\\dot q_c = C^{-1}(f - Kq)`: the
stiffness acts on the *mean* of :math:`q_2`, and that mean is not zero -- switching on
the oscillating parts of :math:`f` at :math:`t = 0` leaves the centre displaced by
:math:`\\delta_2 = -2\\operatorname{Re}\\sum_\\mu(\\mu - A)^{-1}P_sBw_\\mu`
(:math:`\\mu = \\lambda_n, 2\\lambda_n`; :math:`P_s` the slow spectral projector).
Where the large terms of :math:`\\langle f\\rangle` cancel (they do identically for a
free gyroscope), :math:`-C^{-1}K\\delta_2` is of the same order as what is left.  The
complete second-order mean drift is the initial rate of the slow part of :math:`q_2`,

.. math::

    \\langle\\dot q_2\\rangle = \\Pi_q\\left(P_sB\\langle f\\rangle + A\\delta_2\\right),

(:math:`\\Pi_q` the position rows), valid for times long against the nutation period
and short against the slow (north-seeking) period.  The constant part of :math:`f` and
the centre shift are both quadratic in the initial rates.

About the precession the coefficients move with the reference :math:`q_0 + \\dot q_rt`.
Their rate of change is of the order of the torque, like the β drift where the large
terms cancel, and it adds a mean drift that does not grow with :math:`t`
(:meth:`_Averager.moving_rate`; 1 % of the β drift at :math:`\\beta_0 = 0.3` in the
paper's example, negligible for α); it is part of the complete drift.

The symbolic counterparts (the means of the spun-up nutation, the paper's rule with the
derived coefficients) are in :mod:`gyrocompass.analysis.approximation.symbolic.expansion`,
importable from here
too (with SymPy, on first use); the numbers use the generated module.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation._kernels import kernels
from gyrocompass.analysis.approximation.first_order import SMALL_NAMES
from gyrocompass.model import Scenario

# ---------------------------------------------------------------------------------------
# Numbers
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class MeanProducts:
    """Means over one nutation period of the products of the first approximation.

    Attributes
    ----------
    matrix
        :math:`\\langle y_iy_j\\rangle` (6×6) for :math:`y = (\\alpha_1, \\beta_1,
        \\dot\\alpha_1, \\dot\\beta_1, \\ddot\\alpha_1, \\ddot\\beta_1)` (rad, rad/s,
        rad/s²): the nutation part averaged, the nutation centre (slow part) taken at
        :math:`t = 0`.
    """

    matrix: NDArray[np.float64]

    def mean(self, x: str, y: str) -> float:
        """:math:`\\langle xy\\rangle` by the names of :data:`SMALL_NAMES`."""
        return float(self.matrix[SMALL_NAMES.index(x), SMALL_NAMES.index(y)])

    def as_dict(self) -> dict[str, float]:
        """``{"alpha_1*beta_1": ..., ...}`` for the 21 distinct products."""
        out = {}
        for i, x in enumerate(SMALL_NAMES):
            for j in range(i, 6):
                out[f"{x}*{SMALL_NAMES[j]}"] = float(self.matrix[i, j])
        return out


@dataclass(frozen=True, eq=False)
class _SecondOrder:
    means: MeanProducts
    forcing: NDArray[np.float64]
    balance: NDArray[np.float64]
    centre_shift: NDArray[np.float64]
    rate: NDArray[np.float64]


#: Points of the trapezoidal rule on the contour of :meth:`_Averager.moving_rate`.
_CONTOUR_POINTS = 64


class _Averager:
    """The second-order mean drift as a function of the first approximation's initial
    state, for one linearisation."""

    def __init__(self, lin: ap.Linearisation, moving: NDArray[np.float64] | None = None) -> None:
        self.lin = lin
        self.g0 = _generator(lin)
        self.g1 = np.zeros_like(self.g0) if moving is None else moving
        self.a = lin.state_matrix
        self.e = lin.acceleration_rows()
        minv = np.linalg.inv(lin.mass)
        # State forcing of a torque f: x' = Ax + B f.
        self.b = np.vstack([np.zeros((2, 2)), minv])
        split = ap.ModalSplit.of(self.a, np.zeros(4))
        self.lam = split.nutation_root
        self.ps = split.projector
        # Orthonormal basis of the slow invariant subspace: (mu - A) is inverted on it
        # alone, where it is regular (on the whole space mu = lambda_n is an eigenvalue).
        u, _, _ = np.linalg.svd(self.ps)
        self.basis = u[:, :2]
        self.a_slow = self.basis.T @ self.a @ self.basis

    def _forcing(self, u: NDArray[Any], v: NDArray[Any]) -> NDArray[Any]:
        """:math:`-\\tfrac12(u^TQ_iv + v^TQ_iu)` for the two equations."""
        q = self.lin.hessians
        return np.array([-0.5 * (u @ q[i] @ v + v @ q[i] @ u) for i in range(2)])

    def _slow_solve(self, mu: complex, y: NDArray[Any]) -> NDArray[np.complex128]:
        coords = self.basis.T @ (self.ps @ y)
        return self.basis @ np.linalg.solve(mu * np.eye(2) - self.a_slow, coords)

    def moving_rate(self, x0: ArrayLike) -> NDArray[np.float64]:
        """The mean drift added by the coefficients moving with the reference,
        :math:`G(t) = G_0 + G_1t` (see :meth:`SecondApproximation.evaluate`).

        Notes
        -----
        The slow part of a solution of :math:`\\dot z = Gz` is :math:`\\Pi z`, with
        :math:`\\Pi = \\tfrac{1}{2\\pi i}\\oint(\\zeta - G)^{-1}d\\zeta` over the circle
        :math:`|\\zeta| = \\omega_0/2`, which separates the slow exponents (near zero)
        from those at :math:`\\omega_0` and :math:`2\\omega_0`.  For the system
        :math:`(Z, W, \\delta Z)` the resolvent is lower block-triangular: with
        :math:`R = (\\zeta - G_0)^{-1}`, :math:`u_1 = Rz_0`, :math:`u_2 = Ru_1`,
        :math:`u_3 = RG_1u_2`.  The initial rate of the slow part of :math:`\\delta Z`
        is :math:`G_1\\Pi_2z_0 + G_0\\Pi_3z_0`, its :math:`\\dot q_2` rows the
        correction.  (With :math:`G_1 = 0` the same quadrature of :math:`G_0\\Pi_1z_0`
        gives the closed form of :meth:`second_order` to 1e-6.)  The trapezoidal rule
        on the circle converges geometrically, as :math:`2^{-N}` here.
        """
        if not np.any(self.g1):
            return np.zeros(2)
        x = np.asarray(x0, dtype=float)
        z0 = np.concatenate([np.kron(x, x), np.zeros(4)])
        n, radius = len(self.g0), abs(self.lam.imag) / 2.0
        s2 = np.zeros(n, dtype=complex)
        s3 = np.zeros(n, dtype=complex)
        for k in range(_CONTOUR_POINTS):
            zeta = radius * np.exp(2j * np.pi * (k + 0.5) / _CONTOUR_POINTS)
            m = zeta * np.eye(n) - self.g0
            u2 = np.linalg.solve(m, np.linalg.solve(m, z0))
            u3 = np.linalg.solve(m, self.g1 @ u2)
            s2 += zeta * u2
            s3 += zeta * u3
        rate = (self.g1 @ s2 + self.g0 @ s3) / _CONTOUR_POINTS
        return np.real(rate[16:18])

    def second_order(self, x0: ArrayLike) -> _SecondOrder:
        split = ap.ModalSplit.of(self.a, x0)
        yz = self.e @ split.nutation
        ys = self.e @ split.slow
        means = np.outer(ys, ys) + 2.0 * np.real(np.outer(yz, yz.conj()))
        q = self.lin.hessians
        f0 = np.array([-0.5 * np.sum(q[i] * means) for i in range(2)])
        w2 = self._forcing(yz, yz) / 2.0  # e^{2 lambda t}
        w1 = self._forcing(yz, ys)  # e^{lambda t}
        delta = -2.0 * np.real(
            self._slow_solve(2.0 * self.lam, self.b @ w2) + self._slow_solve(self.lam, self.b @ w1)
        )
        rate = (self.a @ delta + self.ps @ (self.b @ f0))[:2] + self.moving_rate(x0)
        balance = np.linalg.solve(self.lin.velocity, f0)
        return _SecondOrder(
            means=MeanProducts(means),
            forcing=f0,
            balance=balance,
            centre_shift=delta[:2],
            rate=np.real(rate),
        )

    def first_order(self, x0: ArrayLike) -> NDArray[np.float64]:
        return ap.ModalSplit.of(self.a, x0).slow[2:]


@dataclass(frozen=True, eq=False)
class AveragedDrift:
    """Mean drift rates of the spin axis from the successive approximations.

    All rates in rad/s, α first.  "Second order" means quadratic in the initial rates
    :math:`(\\dot\\alpha_0, \\dot\\beta_0)`; it is what averaging the second
    approximation gives.

    Attributes
    ----------
    corrected
        Whether the expansion is about the steady precession (True) or about rest.
    initial_rates
        :math:`(\\dot\\alpha_0, \\dot\\beta_0)`.
    reference_rates
        The steady precession :math:`\\dot q_r` (zero when not corrected): the
        zeroth-order drift.
    means
        :class:`MeanProducts` of the nutation started by the initial rates.
    constant_forcing
        :math:`\\langle f\\rangle` (α, β equations), N·m.
    alpha_rate, beta_rate
        The complete second-order mean drift :math:`\\langle\\dot q_2\\rangle`, with the
        part of the coefficients moving with the precession (see the module notes).
    alpha_rate_balance, beta_rate_balance
        The gyroscopic balance :math:`C^{-1}\\langle f\\rangle` with the same means: the
        paper's rule.
    alpha_rate_paper_rule, beta_rate_paper_rule
        The paper's procedure with the derived coefficients: means of the spun-up
        nutation about rest (:func:`averaged_drift_expressions`).
    centre_shift
        :math:`\\delta_2`, rad: the second-order shift of the nutation centre.
    first_order_alpha_rate, first_order_beta_rate
        The drift linear in the initial rates: the stiffness acting on the centre
        offset of the first approximation.
    nutation_alpha_rate, nutation_beta_rate
        The drift of a run minus that of the run from the same angles with zero
        initial rates, as predicted (first plus second order, with the cross terms of
        the precession's own nutation).
    total_alpha_rate, total_beta_rate
        The predicted mean drift of the run: reference + first + second order.
    nutation_frequency
        :math:`\\omega_0` of the operator used, rad/s.
    """

    corrected: bool
    initial_rates: tuple[float, float]
    reference_rates: tuple[float, float]
    means: MeanProducts
    constant_forcing: tuple[float, float]
    alpha_rate: float
    beta_rate: float
    alpha_rate_balance: float
    beta_rate_balance: float
    alpha_rate_paper_rule: float
    beta_rate_paper_rule: float
    centre_shift: tuple[float, float]
    first_order_alpha_rate: float
    first_order_beta_rate: float
    nutation_alpha_rate: float
    nutation_beta_rate: float
    total_alpha_rate: float
    total_beta_rate: float
    nutation_frequency: float


def _pair(x: Sequence[float] | NDArray[Any]) -> tuple[float, float]:
    return float(x[0]), float(x[1])


def _paper_rule(cond: ap.Conditions) -> NDArray[np.float64]:
    """The paper's rule with the derived coefficients, (α, β) rad/s: the constant part
    :math:`\\langle f\\rangle = -\\tfrac12\\sum Q_{ij}\\langle y_iy_j\\rangle` of the
    forcing at rest, with the means of the spun-up nutation, over the gyroscopic
    coefficient
    (:func:`~gyrocompass.analysis.approximation.symbolic.expansion.averaged_drift_expressions`, in
    numbers).
    """
    rest = ap.Linearisation.at(cond)
    h_rest = float(rest.velocity[0, 1])
    means = np.reshape(
        kernels().spun_up_means(cond.je, h_rest, cond.beta, cond.alpha_rate, cond.beta_rate),
        (6, 6),
    )
    forcing = -0.5 * np.sum(rest.hessians * means, axis=(1, 2))
    return np.array([-forcing[1] / h_rest, forcing[0] / h_rest])


def averaged_drift(scenario: Scenario, *, corrected: bool = True) -> AveragedDrift:
    """The mean drift rates of ``scenario``'s spin axis by averaging (eqs. 22–23).

    Parameters
    ----------
    scenario
        Instrument, base motion (frozen at the start) and initial state.
    corrected
        Expand about the steady precession (default) or, as the paper, about rest.

    Notes
    -----
    With :math:`x(\\nu) = (0, 0, \\nu - \\dot q_r)` the first approximation's initial
    state for initial rates :math:`\\nu`, :math:`D_1` the first-order and :math:`D_2`
    the second-order drift (quadratic form):

    * ``alpha_rate`` = :math:`D_2(\\dot q_0)`,
    * ``first_order_alpha_rate`` = :math:`D_1(\\dot q_0)`,
    * ``nutation_alpha_rate`` = :math:`D_1(\\dot q_0) + D_2(x(\\dot q_0)) -
      D_2(x(0))`,
    * ``total_alpha_rate`` = :math:`\\dot\\alpha_r + D_1(x(\\dot q_0)) +
      D_2(x(\\dot q_0))`.
    """
    fa = ap.first_approximation(scenario, corrected=corrected)
    cond = fa.conditions
    lin = fa.linearisation
    av = _Averager(lin, _generator_rate(fa))
    nu = np.array([0.0, 0.0, cond.alpha_rate, cond.beta_rate])
    ref = np.array([0.0, 0.0, *lin.reference_rates])
    second = av.second_order(nu)
    run = av.second_order(nu - ref)
    zero = av.second_order(-ref)
    d1 = av.first_order(nu)
    d1_run = av.first_order(nu - ref)
    nutation = d1 + run.rate - zero.rate
    total = np.array(lin.reference_rates) + d1_run + run.rate
    paper = _paper_rule(cond)
    return AveragedDrift(
        corrected=corrected,
        initial_rates=(cond.alpha_rate, cond.beta_rate),
        reference_rates=lin.reference_rates,
        means=second.means,
        constant_forcing=_pair(second.forcing),
        alpha_rate=float(second.rate[0]),
        beta_rate=float(second.rate[1]),
        alpha_rate_balance=float(second.balance[0]),
        beta_rate_balance=float(second.balance[1]),
        alpha_rate_paper_rule=float(paper[0]),
        beta_rate_paper_rule=float(paper[1]),
        centre_shift=_pair(second.centre_shift),
        first_order_alpha_rate=float(d1[0]),
        first_order_beta_rate=float(d1[1]),
        nutation_alpha_rate=float(nutation[0]),
        nutation_beta_rate=float(nutation[1]),
        total_alpha_rate=float(total[0]),
        total_beta_rate=float(total[1]),
        nutation_frequency=fa.nutation_frequency,
    )


# ---------------------------------------------------------------------------------------
# The second approximation as a solution, and its frequencies
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CombinationFrequency:
    """One exponent :math:`\\mu = \\lambda_i + \\lambda_j` of the forcing of the second
    approximation (products of two first-approximation modes).

    Attributes
    ----------
    label
        Which modes: ``n`` the nutation root :math:`\\lambda_n`, ``n*`` its conjugate,
        ``s1``, ``s2`` the slow roots.
    exponent
        :math:`\\mu`, 1/s.
    """

    label: str
    exponent: complex

    @property
    def angular_frequency(self) -> float:
        """:math:`|\\operatorname{Im}\\mu|`, rad/s."""
        return abs(self.exponent.imag)


@dataclass(frozen=True, eq=False)
class SecondApproximation:
    """The second approximation of a scenario.

    Attributes
    ----------
    first
        The first approximation it is built on.
    characteristic
        (24) as derived: the characteristic polynomial of the operator of (22)–(23),
        which is that of (15), so its roots are those of (16) (of the operator used).
    combination_frequencies
        The exponents of the forcing: the constant part (:math:`\\lambda_n +
        \\bar\\lambda_n`, slow + slow), the nutation harmonic (nutation + slow, resonant:
        secular growth, a shift of the nutation frequency) and :math:`2\\omega_0`.
    """

    first: ap.FirstApproximation
    characteristic: ap.Characteristic
    combination_frequencies: tuple[CombinationFrequency, ...]

    def evaluate(self, t: ArrayLike) -> ap.ApproximateMotion:
        """:math:`q_0 + \\dot q_r t + q_1(t) + q_2(t)` at times ``t``.

        Notes
        -----
        :math:`q_2` is solved exactly: the products :math:`P = x_1\\otimes x_1` obey the
        linear system :math:`\\dot P = (A\\otimes I + I\\otimes A)P`, and
        :math:`\\dot x_2 = Ax_2 + B\\,f(P)`, so :math:`(P, x_2)` is propagated by one
        20×20 generator :math:`G` (no averaging, no truncation of harmonics).  The
        products are those of the homogeneous first approximation (about the precession,
        the response to the ramp of the reference is first order in the torque and its
        products are left out).

        About the precession the coefficients move with the reference
        :math:`q_0 + \\dot q_rt`: :math:`G(t) = G_0 + G_1t`, :math:`G_1 = (\\dot q_r
        \\cdot\\partial_q)G`.  That is kept to first order in :math:`G_1` exactly by
        the constant system :math:`\\dot Z = G_0Z`, :math:`\\dot W = G_0W + Z`
        (:math:`W = tZ`), :math:`\\dot{\\delta Z} = G_0\\delta Z + G_1W`.  It is not of
        higher order: :math:`G_1` is of the order of the torque, like the β drift where
        its large terms cancel, and it changes the mean β drift by a rate that does not
        grow with :math:`t` (1 % at :math:`\\beta_0 = 0.3` in the paper's example).
        """
        tt = ap.times(t)
        fa = self.first
        lin = fa.linearisation
        g0 = _generator(lin)
        n = len(g0)
        big = np.zeros((3 * n, 3 * n))
        for k in range(3):
            big[k * n : (k + 1) * n, k * n : (k + 1) * n] = g0
        big[n : 2 * n, :n] = np.eye(n)
        big[2 * n :, n : 2 * n] = _generator_rate(fa)
        x0 = fa.initial_state
        z0 = np.zeros(3 * n)
        z0[:16] = np.kron(x0, x0)
        z = ap.propagate(big, z0, tt)
        x2 = z[:, 16:20] + z[:, 2 * n + 16 : 2 * n + 20]
        first = fa.evaluate(tt)
        return ap.ApproximateMotion(
            t=tt,
            alpha=first.alpha + x2[:, 0],
            beta=first.beta + x2[:, 1],
            alpha_rate=first.alpha_rate + x2[:, 2],
            beta_rate=first.beta_rate + x2[:, 3],
        )


def _generator(lin: ap.Linearisation) -> NDArray[np.float64]:
    """The 20×20 generator of :math:`(x_1\\otimes x_1, x_2)` for one linearisation."""
    a_mat = lin.state_matrix
    e = lin.acceleration_rows()
    minv = np.linalg.inv(lin.mass)
    quad = np.array([(-0.5 * e.T @ lin.hessians[i] @ e).ravel() for i in range(2)])
    gen = np.zeros((20, 20))
    eye = np.eye(4)
    gen[:16, :16] = np.kron(a_mat, eye) + np.kron(eye, a_mat)
    gen[16:, 16:] = a_mat
    gen[18:20, :16] = minv @ quad
    return gen


def _generator_rate(fa: ap.FirstApproximation) -> NDArray[np.float64]:
    """:math:`G_1 = (\\dot q_r\\cdot\\partial_q)G`: the rate of change of the generator
    along the reference :math:`q_0 + \\dot q_rt` (zero about rest)."""
    lin = fa.linearisation
    ref = lin.reference_rates
    if not any(ref):
        return np.zeros((20, 20))
    cond = fa.conditions
    # Central difference over a step moving the axis by 1e-3 rad: truncation ~1e-6
    # relative, rounding ~1e-13.
    dt = 1e-3 / max(abs(ref[0]), abs(ref[1]))

    def moved(s: float) -> NDArray[np.float64]:
        c = replace(cond, alpha=cond.alpha + ref[0] * s, beta=cond.beta + ref[1] * s)
        return _generator(ap.Linearisation.at(c, ref))

    return (moved(dt) - moved(-dt)) / (2.0 * dt)


def second_approximation(scenario: Scenario, *, corrected: bool = False) -> SecondApproximation:
    """The second approximation (eqs. 22–24) of ``scenario``.

    Parameters
    ----------
    scenario
        Instrument, base motion (frozen at the start) and initial state.
    corrected
        Expand about the steady precession (True) or, as the paper, about rest.
    """
    fa = ap.first_approximation(scenario, corrected=corrected)
    char = fa.operator_characteristic
    roots = char.roots
    labels = ("n", "n*", "s1", "s2")
    combos = []
    for i in range(4):
        for j in range(i, 4):
            combos.append(CombinationFrequency(f"{labels[i]}+{labels[j]}", roots[i] + roots[j]))
    combos.sort(key=lambda cf: (cf.angular_frequency, cf.label))
    return SecondApproximation(first=fa, characteristic=char, combination_frequencies=tuple(combos))

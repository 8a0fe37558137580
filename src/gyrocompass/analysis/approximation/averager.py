"""The averaging over the nutation behind the second approximation: the means of the
products of the first approximation's small quantities, the second-order mean drift as a
function of the first approximation's initial state (frozen coefficients, and the term of
coefficients that move with the precession), and the generator of
:math:`(x_1\\otimes x_1, x_2)` that both the drift and the second approximation run on.

The method is described in :mod:`gyrocompass.analysis.approximation.averaging`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation.first_order import SMALL_NAMES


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


#: Points of the trapezoidal rule on the contour of :meth:`Averager.moving_rate`.
_CONTOUR_POINTS = 64


class Averager:
    """The second-order mean drift as a function of the first approximation's initial
    state, for one linearisation."""

    def __init__(self, lin: ap.Linearisation, moving: NDArray[np.float64] | None = None) -> None:
        self.lin = lin
        self.g0 = generator(lin)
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


def generator(lin: ap.Linearisation) -> NDArray[np.float64]:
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


def generator_rate(fa: ap.FirstApproximation) -> NDArray[np.float64]:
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
        return generator(ap.Linearisation.at(c, ref))

    return (moved(dt) - moved(-dt)) / (2.0 * dt)

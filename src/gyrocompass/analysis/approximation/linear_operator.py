"""The conditions the paper's first approximation is evaluated at, the linear operator of
(15) there and the steady precession that balances the zeroth-order torque, in numbers.

The coefficients are evaluated by the generated functions of
:mod:`gyrocompass.analysis.approximation._kernels`, so nothing here needs SymPy.  The
method is described in :mod:`gyrocompass.analysis.approximation`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.approximation._kernels import kernels
from gyrocompass.analysis.steady.linearise import Conditions as FrozenConditions
from gyrocompass.analysis.steady.linearise import refuse_liquid
from gyrocompass.model import Scenario

#: The coefficients of the determinant (16), in the paper's order.
COEFFICIENT_NAMES = ("A1", "A2", "A3", "B1", "B2", "B3")

#: The small quantities :math:`y` of the first approximation, in the order of the rows
#: and columns of the Hessians and of the means.
SMALL_NAMES = ("alpha_1", "beta_1", "alpha_1_dot", "beta_1_dot", "alpha_1_ddot", "beta_1_ddot")


@dataclass(frozen=True)
class Conditions(FrozenConditions):
    """The numbers the expansion is evaluated at: the frozen base conditions of
    :class:`gyrocompass.analysis.steady.linearise.Conditions` and the expansion point.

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
        frozen = FrozenConditions.of(scenario)  # checks the scenario's type first
        refuse_liquid(scenario, "the paper's first approximation")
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
        """The parameter vector in the order of
        :data:`gyrocompass.analysis.approximation.symbolic.expansion.PARAMETERS`."""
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
        num = kernels()
        p = cond.values(reference_rates)
        mass = np.reshape(num.mass(*p), (2, 2))
        vel = np.reshape(num.velocity(*p), (2, 2))
        stiff = np.reshape(num.stiffness(*p), (2, 2))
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
            hessians=np.reshape(num.hessians(*p), (2, 6, 6)),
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
    num = kernels()
    q = np.zeros(2)
    scale = abs(cond.h) + cond.je
    for _ in range(20):
        p = cond.values(q)
        r = np.array(num.zeroth(*p), dtype=float)
        step = np.linalg.solve(np.reshape(num.velocity(*p), (2, 2)), r)
        q = q - step
        if (
            np.max(np.abs(step)) <= tolerance * (np.max(np.abs(q)) + 1e-300)
            or np.max(np.abs(r)) <= 1e-18 * scale
        ):
            break
    return float(q[0]), float(q[1])

"""The first approximation of the paper's successive approximations (eqs. 12–21), in
numbers: the conditions it is evaluated at, the linear operator of (15), the steady
precession, the solution of (15) and the closed form (19)–(21).

The expansion behind it is :mod:`gyrocompass.analysis.approximation.symbolic.expansion`; its
coefficients are
evaluated by the generated functions of :mod:`gyrocompass.analysis.approximation._kernels`, so
nothing
here needs SymPy.  The method is described in :mod:`gyrocompass.analysis.approximation`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, fields
from typing import Any

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from gyrocompass.analysis.approximation._kernels import kernels
from gyrocompass.analysis.approximation.roots import Characteristic, determinant_coefficients
from gyrocompass.analysis.steady.linearise import Conditions as FrozenConditions
from gyrocompass.analysis.steady.linearise import refuse_liquid
from gyrocompass.model import InputError, Scenario

#: The coefficients of the determinant (16), in the paper's order.
COEFFICIENT_NAMES = ("A1", "A2", "A3", "B1", "B2", "B3")

#: The small quantities :math:`y` of the first approximation, in the order of the rows
#: and columns of the Hessians and of the means.
SMALL_NAMES = ("alpha_1", "beta_1", "alpha_1_dot", "beta_1_dot", "alpha_1_ddot", "beta_1_ddot")


# ---------------------------------------------------------------------------------------
# Conditions and the linear operator
# ---------------------------------------------------------------------------------------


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
    On a uniform grid (steps equal to :math:`10^{-15}` s) the samples are built in blocks
    of :math:`B \\approx \\sqrt{N}`: the first block by steps of :math:`e^{Zh}`, each next
    one as :math:`e^{ZBh}` times the previous, one matrix product per block.  Otherwise
    it steps from one sample to the next with :math:`e^{Z\\Delta t}` (one matrix
    exponential per distinct step).  Either way a sample is reached through at most a
    few hundred products, whose rounding is far below what the approximations are
    compared at.
    """
    out = np.empty((len(t), len(z0)), dtype=np.result_type(generator, z0))
    z = np.array(z0, dtype=out.dtype)
    if len(t) == 0:
        return out
    if t[0] != 0.0:
        z = sla.expm(generator * float(t[0])) @ z
    steps = np.diff(t)
    if len(steps) > 1 and np.all(np.abs(steps - steps[0]) <= 1e-15) and steps[0] > 0.0:
        h = float(steps[0])
        block = max(1, math.isqrt(len(t)))
        phi = sla.expm(generator * h)
        for i in range(min(block, len(t))):
            out[i] = z
            z = phi @ z
        jump = sla.expm(generator * (block * h))
        for start in range(block, len(t), block):
            stop = min(start + block, len(t))
            out[start:stop] = (jump @ out[start - block : stop - block].T).T
        return out
    out[0] = z
    cache: dict[float, NDArray[Any]] = {}
    for i in range(1, len(t)):
        dt = float(t[i] - t[i - 1])
        if dt != 0.0:
            key = round(dt, 15)
            phi = cache.get(key)
            if phi is None:
                phi = sla.expm(generator * dt)
                if len(cache) < 64:
                    cache[key] = phi
            z = phi @ z
        out[i] = z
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
    num = kernels()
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

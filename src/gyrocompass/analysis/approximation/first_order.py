"""The first approximation of the paper's successive approximations (eqs. 15–18), in
numbers: the solution of (15) about rest or about the steady precession, and its split
into the modes.

Its parts have modules of their own and are importable from here too: the conditions,
the linear operator of (15) and the steady precession
(:mod:`~gyrocompass.analysis.approximation.linear_operator`), the sampled motion and its
propagation (:mod:`~gyrocompass.analysis.approximation.motion`) and the closed form
(19)–(21) (:mod:`~gyrocompass.analysis.approximation.closed_form`).  The expansion behind
it is :mod:`gyrocompass.analysis.approximation.symbolic.expansion`; its coefficients are
evaluated by the generated functions of :mod:`gyrocompass.analysis.approximation._kernels`,
so nothing here needs SymPy.  The method is described in
:mod:`gyrocompass.analysis.approximation`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from gyrocompass.analysis.approximation._kernels import kernels
from gyrocompass.analysis.approximation.closed_form import ClosedForm as ClosedForm
from gyrocompass.analysis.approximation.closed_form import closed_form as closed_form
from gyrocompass.analysis.approximation.linear_operator import (
    COEFFICIENT_NAMES as COEFFICIENT_NAMES,
)
from gyrocompass.analysis.approximation.linear_operator import SMALL_NAMES as SMALL_NAMES
from gyrocompass.analysis.approximation.linear_operator import Coefficients as Coefficients
from gyrocompass.analysis.approximation.linear_operator import Conditions as Conditions
from gyrocompass.analysis.approximation.linear_operator import Linearisation as Linearisation
from gyrocompass.analysis.approximation.linear_operator import Shorthand as Shorthand
from gyrocompass.analysis.approximation.linear_operator import (
    precession_rates as precession_rates,
)
from gyrocompass.analysis.approximation.motion import ApproximateMotion as ApproximateMotion
from gyrocompass.analysis.approximation.motion import propagate as propagate
from gyrocompass.analysis.approximation.motion import times as times
from gyrocompass.analysis.approximation.roots import Characteristic, determinant_coefficients
from gyrocompass.model import Scenario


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

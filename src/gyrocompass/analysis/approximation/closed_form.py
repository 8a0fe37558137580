"""The closed form (19)–(21) of the paper's first approximation for a spun-up rotor, in
numbers.  The method is described in :mod:`gyrocompass.analysis.approximation`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from gyrocompass.analysis.approximation.linear_operator import Conditions, Linearisation
from gyrocompass.analysis.approximation.motion import ApproximateMotion, times
from gyrocompass.model import InputError, Scenario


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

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
(:meth:`~gyrocompass.analysis.approximation.averager.Averager.moving_rate`; 1 % of the
β drift at :math:`\\beta_0 = 0.3` in the paper's example, negligible for α); it is part
of the complete drift.

The averaging itself is in :mod:`~gyrocompass.analysis.approximation.averager`, the
second approximation as a solution in
:mod:`~gyrocompass.analysis.approximation.second_approximation` (its names importable
from here).  The symbolic counterparts (the means of the spun-up nutation, the paper's
rule with the derived coefficients) are in
:mod:`gyrocompass.analysis.approximation.symbolic.expansion` (which needs SymPy); the
numbers here use the generated module.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation._kernels import kernels
from gyrocompass.analysis.approximation.averager import Averager, MeanProducts, generator_rate
from gyrocompass.analysis.approximation.second_approximation import (
    CombinationFrequency as CombinationFrequency,
)
from gyrocompass.analysis.approximation.second_approximation import (
    SecondApproximation as SecondApproximation,
)
from gyrocompass.analysis.approximation.second_approximation import (
    second_approximation as second_approximation,
)
from gyrocompass.model import Scenario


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
    av = Averager(lin, generator_rate(fa))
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

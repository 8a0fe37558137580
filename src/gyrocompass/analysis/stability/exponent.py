r"""The largest Floquet exponent of a scenario's own periodic base motion.

A ship on a steady course and speed whose base carries harmonics (surge, sway, heave)
and deck oscillations (roll, pitch, yaw) with a common period :math:`T`
(:func:`~gyrocompass.analysis.stability.periodic.base_period`) makes the equations of
:func:`~gyrocompass.simulate` periodic.  The largest characteristic exponent

.. math::

    \lambda_{max} = \frac{\ln\max_k|\mu_k|}{T},

:math:`\mu_k` the Floquet multipliers about the periodic motion, is the growth rate of
the worst small disturbance: positive on an unstable base, zero (to the stated error)
on a stable one, negative with damping.  It is computed either directly
(:func:`~gyrocompass.analysis.stability.periodic.floquet` on the scenario's own base)
or, for excitations far below the nutation, by the slow analysis of
:mod:`~gyrocompass.analysis.stability.slow` (the reduced model, or the scaled inertia).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from gyrocompass.analysis.stability.monodromy import FloquetResult
from gyrocompass.analysis.stability.periodic import SEPARATION, TOLERANCE, PeriodicSystem
from gyrocompass.analysis.stability.slow import SLOW_METHODS, SlowAnalysis, SlowFloquetResult
from gyrocompass.model import InputError, Scenario

METHODS: tuple[str, ...] = ("auto", "direct", "slow")
# "auto" takes the slow analysis from this inertia scale k on (the nutation 4 x 500
# times faster than the excitation): the scaled route's three runs, at k, 2k and 4k,
# cost 1/k + 1/(2k) + 1/(4k) of the direct one (under 44 % from k = 4), for an
# extrapolation error it states; below it the direct analysis is cheaper, or not much
# dearer, and exact.  The reduced route is cheaper still, and its error, of relative
# order (excitation / nutation)^2, is far below the margin there.
SLOW_FROM = 4.0


@dataclass(frozen=True)
class LargestExponent:
    r"""The largest Floquet exponent of a scenario's base motion.

    Attributes
    ----------
    exponent
        :math:`\lambda_{max}`, 1/s.
    error
        Its error bound, 1/s: the verdict's margin on the spectral radius :math:`\rho`
        as an exponent, :math:`\ln(1 + \text{margin}/\rho)/T`, plus, for the slow
        analysis, the extrapolation's error
        (:attr:`~gyrocompass.analysis.stability.SlowFloquetResult.exponent_error`).
    method
        ``"direct"`` (the real instrument integrated over the period) or ``"slow"``
        (:attr:`~gyrocompass.analysis.stability.SlowFloquetResult.method` says which:
        the reduced model, or the equatorial inertia scaled up and extrapolated back).
    period
        :math:`T`, s: the common period of the base's excitations.
    verdict
        ``"stable"``, ``"unstable"``, ``"no periodic motion"`` (the shooting found no
        periodic motion near the rest point: a direct resonance) or, for the slow
        analysis, ``"undecided"`` (its error bar straddles zero: an edge nearer than it).
    analysis
        The analysis behind it (multipliers, margin, the periodic motion).
    """

    exponent: float
    error: float
    method: Literal["direct", "slow"]
    period: float
    verdict: str
    analysis: FloquetResult | SlowFloquetResult

    @property
    def stable(self) -> bool:
        return self.verdict == "stable"


def _as_exponent(res: FloquetResult) -> float:
    """The margin on :math:`\\rho` of ``res`` as an error of its exponent, 1/s."""
    return math.log1p(res.margin / res.spectral_radius) / res.period


def largest_floquet_exponent(
    scenario: Scenario,
    *,
    method: str = "auto",
    tolerance: float = TOLERANCE,
    separation: float = SEPARATION,
    slow_method: str = "reduced",
) -> LargestExponent:
    r"""The largest Floquet exponent of ``scenario`` on its own periodic base motion.

    Parameters
    ----------
    scenario
        A ship on a steady course and speed (no legs, latitude held) with at least one
        harmonic or deck oscillation, all with a common period; instrument with any
        damping, friction or added parts.
    method
        ``"direct"``: the Floquet analysis of the real instrument over the period.
        ``"slow"``: the slow analysis of ``slow_method``.  ``"auto"``
        (default): slow where it scales the inertia by at least :data:`SLOW_FROM`
        (:math:`k = \omega_n/(\text{separation}\max(\nu_{max}, \omega_s))`), direct
        otherwise.
    tolerance
        heyoka's tolerance of the integrations over a period.
    separation
        The slow analysis's separation of the nutation from the slow motion: the
        excitations must be that many times slower (and the scaled route keeps its
        nutation that many times faster).
    slow_method
        ``"reduced"`` (default: the reduced model's Floquet analysis) or ``"scaled"``
        (the scaled inertia, extrapolated).

    Returns
    -------
    LargestExponent

    Raises
    ------
    InputError
        Before any integration: ``"no periodic excitation"`` for a base with neither
        harmonics nor oscillations; a voyage (legs, ``follow_latitude``); periods without a
        common period; an unknown method or slow method; ``method = "slow"`` for an
        excitation that is not slow.
    """
    if method not in METHODS:
        raise InputError(f"method must be one of {', '.join(METHODS)}; got {method!r}")
    if slow_method not in SLOW_METHODS:
        raise InputError(
            f"slow method must be one of {', '.join(SLOW_METHODS)}; got {slow_method!r}"
        )
    if not (math.isfinite(separation) and separation > 1.0):
        raise InputError(f"separation must be a number above 1; got {separation!r}")
    ps = PeriodicSystem.of_base(scenario)
    if method != "direct":
        slow = SlowAnalysis.of(ps, slow_method, tolerance=tolerance, separation=separation)
        w_n, w_s = slow.modes.nutation_frequency, slow.modes.slow_frequency
        if method == "slow" or ps.inertia_scale(w_n, w_s, separation) >= SLOW_FROM:
            res_slow = slow.analyse(ps)
            return LargestExponent(
                exponent=res_slow.largest_exponent,
                error=res_slow.exponent_error,
                method="slow",
                period=ps.period,
                verdict=res_slow.verdict,
                analysis=res_slow,
            )
    res = ps.floquet(ps.flow(tolerance))
    return LargestExponent(
        exponent=res.largest_exponent,
        error=_as_exponent(res),
        method="direct",
        period=ps.period,
        verdict=res.verdict,
        analysis=res,
    )

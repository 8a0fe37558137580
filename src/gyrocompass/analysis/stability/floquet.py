r"""Floquet analysis of a scenario on a shaken base: its ship on a steady course and speed,
shaken by one harmonic (:class:`~gyrocompass.analysis.stability.periodic.Excitation`).

:func:`floquet` analyses the exact equations of motion directly; :func:`slow_floquet` makes
an excitation far below the nutation affordable, by the reduced model (the precession
equations) or by scaling the equatorial inertia and extrapolating
(:mod:`gyrocompass.analysis.stability.slow`).  Both build the shaken base's periodic
system (:class:`~gyrocompass.analysis.stability.periodic.PeriodicSystem`) and run the
Floquet engine of :mod:`gyrocompass.analysis.stability.monodromy` on it.
"""

from __future__ import annotations

from gyrocompass.analysis.stability.monodromy import FloquetResult
from gyrocompass.analysis.stability.periodic import (
    SEPARATION,
    TOLERANCE,
    Excitation,
    PeriodicSystem,
)
from gyrocompass.analysis.stability.slow import SlowAnalysis, SlowFloquetResult
from gyrocompass.model import Scenario


def floquet(
    scenario: Scenario, excitation: Excitation, *, tolerance: float = TOLERANCE
) -> FloquetResult:
    r"""Floquet multipliers of the exact equations of motion about the periodic motion.

    The base is ``scenario``'s ship on its steady course and speed, shaken by
    ``excitation`` alone.  The periodic motion :math:`y_p(t)` is found by Newton
    shooting from the quiet base's rest point; the monodromy matrix is the solution of
    heyoka's variational equations of the same right-hand side as
    :func:`~gyrocompass.simulate` over one period :math:`T = 2\pi/\nu`.

    Returns
    -------
    FloquetResult
        Multipliers, exponents, the verdict with its margin, and the periodic motion's
        start :math:`y_p(0)`.
    """
    ps = PeriodicSystem.of(scenario, excitation)
    return ps.floquet(ps.flow(tolerance))


def slow_floquet(
    scenario: Scenario,
    excitation: Excitation,
    *,
    method: str = "reduced",
    separation: float = SEPARATION,
    tolerance: float = TOLERANCE,
) -> SlowFloquetResult:
    r"""Floquet analysis of an excitation far below the nutation, made affordable.

    One period of an excitation near the north-seeking frequency spans some :math:`10^7`
    nutation periods (81 minutes per point on the paper's example,
    ``benchmarks/stability_chart.py``).  Two methods (:mod:`~gyrocompass.analysis.
    stability.slow`) give the real instrument's north-seeking multipliers with an error:

    * ``"reduced"`` (default): the Floquet analysis of the precession equations, the
      nutation-averaged model of the same equations of motion (a few milliseconds);
    * ``"scaled"``: the full equations with :math:`J_e` multiplied by
      :math:`k = \omega_n/(\text{separation}\cdot\max(\nu, \omega_s))`, :math:`2k`
      and :math:`4k`, the pair's trace and product extrapolated quadratically to the
      real instrument.

    Returns
    -------
    SlowFloquetResult
        The real instrument's exponent with its error bar and interval, its
        north-seeking multipliers, and the verdict (``"undecided"`` when the interval
        straddles zero).

    Raises
    ------
    InputError
        An unknown method, or an excitation that is not slow (the nutation less than
        ``separation`` times faster: use :func:`floquet`).
    """
    ps = PeriodicSystem.of(scenario, excitation)
    analysis = SlowAnalysis.of(ps, method, tolerance=tolerance, separation=separation)
    return analysis.analyse(ps)

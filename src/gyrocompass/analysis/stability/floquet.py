r"""Floquet analysis of a scenario on a shaken base: its ship on a steady course and speed,
shaken by one harmonic (:class:`~gyrocompass.analysis.stability.periodic.Excitation`).

:func:`floquet` analyses the exact equations of motion directly; :func:`slow_floquet` makes
an excitation far below the nutation affordable by scaling the equatorial inertia and
extrapolating.  Both build the shaken base's periodic system
(:class:`~gyrocompass.analysis.stability.periodic.PeriodicSystem`) and run the Floquet
engine of :mod:`gyrocompass.analysis.stability.monodromy` on it.
"""

from __future__ import annotations

import math

from gyrocompass.analysis.stability.monodromy import FloquetResult
from gyrocompass.analysis.stability.periodic import (
    SEPARATION,
    TOLERANCE,
    Excitation,
    PeriodicSystem,
    SlowFloquetResult,
)
from gyrocompass.model import InputError, Scenario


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
    separation: float = SEPARATION,
    tolerance: float = TOLERANCE,
) -> SlowFloquetResult:
    r"""Floquet analysis of an excitation far below the nutation, made affordable.

    One period of an excitation near the north-seeking frequency spans some :math:`10^7`
    nutation periods (81 minutes per point on the paper's example,
    ``benchmarks/stability_chart.py``).  The slow motion depends on :math:`J_e` only
    through terms of relative size :math:`J_e\omega/H` (the modes' expansion in
    :func:`~gyrocompass.analysis.steady.modes`), while the nutation frequency is
    :math:`H/J_e`.  So :math:`J_e` is multiplied by
    :math:`k = \omega_n/(\text{separation}\cdot\max(\nu, \omega_s))`, which keeps the
    nutation ``separation`` times faster than both and cuts the steps by :math:`k`; the
    analysis is repeated at :math:`2k` and :math:`4k` and the largest exponent
    extrapolated quadratically to :math:`s = 1` (:class:`SlowFloquetResult`), with the
    quadratic correction's size as its error.

    Raises
    ------
    InputError
        If the excitation is not slow (:math:`k \le 1`: use :func:`floquet`).
    """
    if not (math.isfinite(separation) and separation > 1.0):
        raise InputError(f"separation must be a number above 1; got {separation!r}")
    ps = PeriodicSystem.of(scenario, excitation)
    w_n, w_s = ps.mode_frequencies()
    return ps.slow_floquet(ps.flow(tolerance), w_n, w_s, separation)

"""The averaged model against the exact solution's nutation mean.

The *nutation mean* of the exact solution at time :math:`t_c` is the average of the exact
angles over one nutation period :math:`T_n = 2\\pi/\\omega_n`, taken as the mean of
:math:`N` samples spaced :math:`T_n/N` apart,

.. math::

    \\bar q(t_c) = \\frac1N\\sum_{j=0}^{N-1} q(t_0 + jT_n/N), \\qquad
    t_c = t_0 + \\frac{N-1}{2N}T_n,

which is exact for the nutation and its harmonics below :math:`N/2` and, for the slow
part, equals its value at the centroid :math:`t_c` up to :math:`T_n^2\\ddot q/24`.  That
last term is a property of the mean, not of either model, so the averaged model is put
through the same mean on the same samples before the two are compared.
:math:`\\omega_n` is the nutation frequency of :func:`~gyrocompass.analysis.steady.modes` at
the start (:math:`\\sqrt{\\det B_0}` where the equilibrium is undefined); it moves with
the base rates by a relative :math:`\\sim 2P/\\omega_n` (:math:`10^{-8}` for a ship),
which leaves a part :math:`\\pi\\,\\delta T_n/T_n` of the
nutation's amplitude in the mean.  The exact run samples only these windows, so a day
costs its integration and not its output.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.steady.modes import modes
from gyrocompass.model import ComputationError, InputError, Scenario
from gyrocompass.solvers import Trajectory, choose_model, simulate

#: Samples per nutation period of the nutation mean.
SAMPLES_PER_PERIOD = 32


@dataclass(frozen=True, eq=False)
class AveragedComparison:
    """The averaged model and the exact solution's nutation mean at the same times.

    Attributes
    ----------
    t
        The centroids :math:`t_c` of the averaging windows, s.
    exact_alpha, exact_beta
        The exact solution's nutation means there, rad.
    averaged_alpha, averaged_beta
        The averaged model's mean over the same samples, rad.
    nutation_period
        :math:`T_n`, s.
    samples_per_period
        :math:`N`.
    exact, averaged
        The two runs (the exact one sampled on the windows only).
    """

    t: NDArray[np.float64]
    exact_alpha: NDArray[np.float64]
    exact_beta: NDArray[np.float64]
    averaged_alpha: NDArray[np.float64]
    averaged_beta: NDArray[np.float64]
    nutation_period: float
    samples_per_period: int
    exact: Trajectory
    averaged: Trajectory

    @property
    def max_abs_dalpha(self) -> float:
        """:math:`\\max|\\Delta\\alpha|` over the windows, rad."""
        return float(np.max(np.abs(self.averaged_alpha - self.exact_alpha)))

    @property
    def max_abs_dbeta(self) -> float:
        """:math:`\\max|\\Delta\\beta|` over the windows, rad."""
        return float(np.max(np.abs(self.averaged_beta - self.exact_beta)))

    @property
    def speedup(self) -> float:
        """Exact over averaged wall time (integration alone, compilation excluded)."""
        return self.exact.wall_time / self.averaged.wall_time

    def to_dict(self) -> dict[str, Any]:
        return {
            "duration_s": float(self.t[-1]) if len(self.t) else 0.0,
            "windows": len(self.t),
            "nutation_period_s": self.nutation_period,
            "samples_per_period": self.samples_per_period,
            "max_abs_dalpha_rad": self.max_abs_dalpha,
            "max_abs_dbeta_rad": self.max_abs_dbeta,
            "exact_wall_time_s": self.exact.wall_time,
            "averaged_wall_time_s": self.averaged.wall_time,
            "exact_status": self.exact.status,
            "averaged_status": self.averaged.status,
        }


def _nutation_frequency(scenario: Scenario) -> float:
    """:math:`\\omega_n` of the linearised equations at the equilibrium; where that is
    undefined (no north to seek: a laboratory base) or not found,
    :math:`\\sqrt{\\det B_0}`, which leaves out the stiffness's relative
    :math:`3\\cdot10^{-7}`."""
    try:
        return modes(scenario).nutation_angular_frequency
    except (InputError, ComputationError):
        return choose_model(scenario, "averaged").nutation_angular_frequency


def _window_means(trajectory: Trajectory, windows: int, n: int) -> NDArray[np.float64]:
    """(α, β) averaged over each window of ``n`` consecutive samples, ``(windows, 2)``."""
    q = np.column_stack([trajectory.alpha, trajectory.beta])[: windows * n]
    return q.reshape(windows, n, 2).mean(axis=1)


def window_starts(duration: float, windows: int, period: float) -> NDArray[np.float64]:
    """Starts of ``windows`` averaging windows spread over ``[0, duration]``, the last
    one ending at ``duration``."""
    return np.linspace(0.0, duration - period, windows)


def compare_averaged(
    scenario: Scenario,
    duration: float,
    *,
    windows: int = 24,
    samples_per_period: int = SAMPLES_PER_PERIOD,
    tolerance: float | None = None,
) -> AveragedComparison:
    """Run the exact and the averaged model and compare them on ``windows`` windows.

    Parameters
    ----------
    scenario
        The problem.
    duration
        s; at least ``windows`` nutation periods.
    windows
        Number of averaging windows (at least 1), spread evenly, the last one ending at
        ``duration``.
    samples_per_period
        :math:`N` (at least 4).
    tolerance
        Both runs' tolerance (default: the scenario's).

    Returns
    -------
    AveragedComparison
        Only the windows the exact run completed are compared.
    """
    if windows < 1:
        raise InputError(f"windows must be at least 1; got {windows}")
    if samples_per_period < 4:
        raise InputError(f"samples_per_period must be at least 4; got {samples_per_period}")
    period = 2.0 * math.pi / _nutation_frequency(scenario)
    if not duration >= windows * period:
        raise InputError(
            f"duration must be at least windows = {windows} nutation periods "
            f"({windows * period:.6g} s); got {duration:g} s"
        )
    n = samples_per_period
    starts = window_starts(duration, windows, period)
    grid = (starts[:, None] + np.arange(n)[None, :] * (period / n)).ravel()
    exact = simulate(scenario, duration=duration, tolerance=tolerance, times=grid)
    averaged = simulate(
        scenario, duration=duration, tolerance=tolerance, model="averaged", times=grid
    )
    k = min(len(exact.t), len(averaged.t)) // n
    centres = starts[:k] + (n - 1) / (2 * n) * period
    exact_mean, averaged_mean = (_window_means(tr, k, n) for tr in (exact, averaged))
    return AveragedComparison(
        t=centres,
        exact_alpha=exact_mean[:, 0],
        exact_beta=exact_mean[:, 1],
        averaged_alpha=averaged_mean[:, 0],
        averaged_beta=averaged_mean[:, 1],
        nutation_period=period,
        samples_per_period=n,
        exact=exact,
        averaged=averaged,
    )

"""The sample times of a run: every output step, or times the caller gives."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gyrocompass.model import InputError, SimulationSettings


class RegularTimes:
    """The output times ``min(i*step, t_end)``, ``i = 0..n-1``, and ``t_end`` itself if
    the steps do not land on it; computed a chunk at a time, never as one array."""

    def __init__(self, t_end: float, step: float) -> None:
        self.t_end, self.step = t_end, step
        self.n_regular = int(np.floor(t_end / step + 1e-9)) + 1
        # Clamp: n*step can round above the duration, and the last sample must be kept.
        last = min((self.n_regular - 1) * step, t_end)
        self.n = self.n_regular + (1 if last < t_end - 1e-12 * t_end else 0)

    def times(self, i0: int, i1: int) -> NDArray[np.float64]:
        t = np.minimum(np.arange(i0, min(i1, self.n_regular)) * self.step, self.t_end)
        if i1 > self.n_regular:
            t = np.append(t, self.t_end)
        return t

    def time(self, i: int) -> float:
        return float(self.times(i, i + 1)[0])

    def first(self, b: float, *, inclusive: bool) -> int:
        """The first index whose time is ``>= b`` (``inclusive``) or ``> b``."""
        i = min(max(math.floor(b / self.step) - 1, 0), self.n)

        def before(k: int) -> bool:
            t = self.time(k)
            return t < b if inclusive else t <= b

        while i < self.n and before(i):
            i += 1
        return i


class GivenTimes:
    """Output times given by the caller (finite, increasing, within ``[0, duration]``),
    with the interface of :class:`RegularTimes`."""

    def __init__(self, settings: SimulationSettings, times: ArrayLike) -> None:
        self.t_end = settings.duration
        self.grid = _checked(times, self.t_end)
        self.n = len(self.grid)

    def times(self, i0: int, i1: int) -> NDArray[np.float64]:
        return self.grid[i0:i1]

    def time(self, i: int) -> float:
        return float(self.grid[i])

    def first(self, b: float, *, inclusive: bool) -> int:
        """The first index whose time is ``>= b`` (``inclusive``) or ``> b``."""
        return int(np.searchsorted(self.grid, b, side="left" if inclusive else "right"))


def _checked(times: ArrayLike, t_end: float) -> NDArray[np.float64]:
    grid = np.asarray(times, dtype=float).ravel()
    if not len(grid) or not np.all(np.isfinite(grid)):
        raise InputError(f"times must be a non-empty array of finite values; got {grid!r}")
    if np.any(np.diff(grid) <= 0.0) or grid[0] < 0.0 or grid[-1] > t_end:
        raise InputError(
            f"times must increase strictly within [0, duration = {t_end:g} s]; "
            f"got values from {grid.min():g} s to {grid.max():g} s"
        )
    return grid


def sample_times(
    settings: SimulationSettings, times: ArrayLike | None = None
) -> RegularTimes | GivenTimes:
    """The sample times of a run: ``times`` checked, or every output step of
    :meth:`~gyrocompass.model.SimulationSettings.step` from 0 to the duration (its last
    sample exactly at the duration)."""
    if times is None:
        return RegularTimes(settings.duration, settings.step())
    return GivenTimes(settings, times)


def output_grid(
    settings: SimulationSettings, times: ArrayLike | None = None
) -> NDArray[np.float64]:
    """The times of :func:`sample_times` as one array."""
    grid = sample_times(settings, times)
    return grid.times(0, grid.n)

"""The sample times of a run: every output step, or times the caller gives."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gyrocompass.model import InputError, SimulationSettings


def output_grid(
    settings: SimulationSettings, times: ArrayLike | None = None
) -> NDArray[np.float64]:
    """``times`` checked (finite, increasing, within ``[0, duration]``), or the uniform
    grid of :meth:`~gyrocompass.model.SimulationSettings.step` from 0 to the duration
    (its last sample exactly at the duration)."""
    t_end = settings.duration
    if times is not None:
        grid = np.asarray(times, dtype=float).ravel()
        if not len(grid) or not np.all(np.isfinite(grid)):
            raise InputError(f"times must be a non-empty array of finite values; got {grid!r}")
        if np.any(np.diff(grid) <= 0.0) or grid[0] < 0.0 or grid[-1] > t_end:
            raise InputError(
                f"times must increase strictly within [0, duration = {t_end:g} s]; "
                f"got values from {grid.min():g} s to {grid.max():g} s"
            )
        return grid
    step = settings.step()
    n = int(np.floor(t_end / step + 1e-9)) + 1
    # Clamp: n*step can round above the duration, and the last sample must be kept.
    grid = np.minimum(np.arange(n) * step, t_end)
    if grid[-1] < t_end - 1e-12 * t_end:
        grid = np.append(grid, t_end)
    return grid

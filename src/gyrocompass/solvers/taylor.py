"""heyoka's adaptive Taylor integrator, compiled once per system shape and tolerance."""

from __future__ import annotations

import copy
import time
from functools import cache
from typing import Any

import heyoka as hy
import numpy as np

from gyrocompass.equations import System


@cache
def _compiled(system: System, tolerance: float, n_pars: int) -> Any:
    """Build the symbolic system in heyoka and JIT-compile it (cached per process)."""
    y = hy.make_vars(*system.states)
    p = [hy.par[i] for i in range(n_pars)]
    f = system.rhs(hy, hy.time, y, p)
    sys = list(zip(y, f, strict=True))
    return hy.taylor_adaptive(sys, [0.0] * len(y), pars=[0.0] * n_pars, tol=tolerance)


def integrator(system: System, tolerance: float, n_pars: int) -> tuple[Any, float]:
    """A fresh copy of the compiled integrator and the time it took to get it."""
    start = time.perf_counter()
    ta = copy.deepcopy(_compiled(system, tolerance, n_pars))
    return ta, time.perf_counter() - start


class TaylorStepper:
    """Propagate one segment after another, sampling on a grid."""

    name = "taylor"

    def __init__(self, system: System, tolerance: float, n_pars: int) -> None:
        self._ta, self.setup_time = integrator(system, tolerance, n_pars)
        self._n = len(system.states)
        self.steps = 0

    def reset(self, t0: float, y0: list[float], pars: list[float]) -> None:
        self._ta.time = t0
        self._ta.state[:] = y0
        self._ta.pars[:] = pars

    def set_pars(self, pars: list[float]) -> None:
        self._ta.pars[:] = pars

    @property
    def time(self) -> float:
        return float(self._ta.time)

    @property
    def state(self) -> np.ndarray:
        return np.array(self._ta.state)

    def sample(self, grid: np.ndarray) -> tuple[np.ndarray, str | None]:
        """States on ``grid`` (which starts at or after the current time)."""
        if grid[0] > self._ta.time:
            err = self.advance(float(grid[0]))
            if err:
                return np.empty((0, self._n)), err
        res = self._ta.propagate_grid(grid)
        outcome, steps, out = res[0], res[3], res[-1]
        self.steps += int(steps)
        if outcome != hy.taylor_outcome.time_limit:
            return np.asarray(out), f"heyoka stopped with outcome {outcome}"
        return np.asarray(out), None

    def advance(self, t: float) -> str | None:
        res = self._ta.propagate_until(t)
        self.steps += int(res[3])
        if res[0] != hy.taylor_outcome.time_limit:
            return f"heyoka stopped with outcome {res[0]}"
        return None

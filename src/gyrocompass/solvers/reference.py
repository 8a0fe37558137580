"""SciPy's ``solve_ivp`` (DOP853, Radau): the independent reference integrators."""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp

from gyrocompass.equations import System

# solve_ivp raises rtol below 100 machine epsilons (with a warning); we do it explicitly.
MIN_RTOL = 100 * np.finfo(float).eps
_METHODS = {"dop853": "DOP853", "radau": "Radau"}


class ScipyStepper:
    """Same interface as :class:`~gyrocompass.solvers.taylor.TaylorStepper`."""

    def __init__(self, method: str, system: System, tolerance: float) -> None:
        start = time.perf_counter()
        self.name = method
        self._method = _METHODS[method]
        self._system = system
        self.rtol = max(tolerance, MIN_RTOL)
        self.steps = 0
        self._t = 0.0
        self._y = np.zeros(len(system.states))
        self._p: list[float] = []
        self.setup_time = time.perf_counter() - start

    def _fun(self, t: float, y: np.ndarray) -> list[float]:
        return self._system.rhs(math, t, list(y), self._p)

    def reset(self, t0: float, y0: list[float], pars: list[float]) -> None:
        self._t, self._y, self._p = t0, np.array(y0, dtype=float), list(pars)

    def set_pars(self, pars: list[float]) -> None:
        self._p = list(pars)

    @property
    def time(self) -> float:
        return self._t

    @property
    def state(self) -> np.ndarray:
        return self._y.copy()

    def _solve(self, t_end: float, t_eval: np.ndarray | None) -> tuple[Any, str | None]:
        # Absolute tolerance: angles are small, so scale it down with the relative one.
        sol = solve_ivp(
            self._fun,
            (self._t, t_end),
            self._y,
            method=self._method,
            t_eval=t_eval,
            rtol=self.rtol,
            atol=self.rtol * 1e-3,
        )
        self.steps += int(sol.nfev)
        if sol.status != 0:
            return sol, f"solve_ivp ({self._method}) failed: {sol.message}"
        self._t, self._y = t_end, sol.y[:, -1].copy()
        return sol, None

    def sample(self, grid: np.ndarray) -> tuple[np.ndarray, str | None]:
        if grid[0] > self._t:
            err = self.advance(float(grid[0]))
            if err:
                return np.empty((0, len(self._y))), err
        if len(grid) == 1:
            return self._y[None, :].copy(), None
        sol, err = self._solve(float(grid[-1]), grid)
        return sol.y.T.copy(), err

    def advance(self, t: float) -> str | None:
        if t <= self._t:
            return None
        _, err = self._solve(t, None)
        return err

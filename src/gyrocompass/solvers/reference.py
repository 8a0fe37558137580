"""SciPy's DOP853 and Radau: the independent reference integrators.

The solver is stepped by hand (``OdeSolver.step``) rather than through ``solve_ivp``
so that a stop request is seen after every step, and so that one solver object runs
through a whole segment of the voyage: the steps taken do not depend on how the
output grid is cut into chunks.
"""

from __future__ import annotations

import math
import sys
import time
from typing import Any

import numpy as np

from gyrocompass.equations import System
from gyrocompass.solvers.taylor import KeepGoing

# solve_ivp raises rtol below 100 machine epsilons (with a warning); we do it explicitly.
MIN_RTOL = 100 * np.finfo(float).eps
_METHODS = {"dop853": "DOP853", "radau": "Radau"}


def _import_integrate() -> tuple[Any, float]:
    """``scipy.integrate`` and the seconds its import took here (0 once loaded)."""
    start = time.perf_counter()
    loaded = "scipy.integrate" in sys.modules
    import scipy.integrate

    return scipy.integrate, 0.0 if loaded else time.perf_counter() - start


class ScipyStepper:
    """Same interface as :class:`~gyrocompass.solvers.taylor.TaylorStepper`."""

    setup = "none"  # nothing to compile

    def __init__(self, method: str, system: System, tolerance: float) -> None:
        self._integrate, self.import_time = _import_integrate()
        start = time.perf_counter()
        self.name = method
        self._method = _METHODS[method]
        self._system = system
        self.rtol = max(tolerance, MIN_RTOL)
        self.steps = 0
        self._t = 0.0
        self._y = np.zeros(len(system.states))
        self._p: list[float] = []
        self._solver: Any = None
        self._nfev = 0  # evaluations counted from solvers already discarded
        self.setup_time = time.perf_counter() - start

    def _fun(self, t: float, y: np.ndarray) -> list[float]:
        return self._system.rhs(math, t, list(y), self._p)

    def reset(self, t0: float, y0: list[float], pars: list[float]) -> None:
        self._t, self._y, self._p = t0, np.array(y0, dtype=float), list(pars)
        self._solver = None

    def set_pars(self, pars: list[float], t_end: float | None = None) -> None:
        """New parameters from the current time; ``t_end`` bounds the segment they hold
        on (one solver object runs through it)."""
        self._p = list(pars)
        self._drop_solver()
        if t_end is not None and t_end > self._t:
            self._new_solver(t_end)

    def _drop_solver(self) -> None:
        if self._solver is not None:
            self._nfev += int(self._solver.nfev)
            self._solver = None

    def _new_solver(self, t_end: float) -> None:
        # Absolute tolerance: angles are small, so scale it down with the relative one.
        cls = getattr(self._integrate, self._method)
        self._solver = cls(
            self._fun, self._t, self._y, t_end, rtol=self.rtol, atol=self.rtol * 1e-3
        )

    @property
    def time(self) -> float:
        return self._t

    @property
    def state(self) -> np.ndarray:
        return self._y.copy()

    def _count(self) -> None:
        self.steps = self._nfev + (int(self._solver.nfev) if self._solver is not None else 0)

    def _march(
        self, t_end: float, grid: np.ndarray | None, keep_going: KeepGoing | None
    ) -> tuple[list[np.ndarray], str | None]:
        """Step until ``t_end``; rows of ``grid`` passed on the way are interpolated."""
        if self._solver is None or self._solver.t_bound < t_end:
            self._drop_solver()
            self._new_solver(t_end)
        solver, rows, i = self._solver, [], 0
        if grid is not None:
            while i < len(grid) and grid[i] <= self._t:
                rows.append(self._y.copy())
                i += 1
        try:
            while self._t < t_end:
                if keep_going is not None and not keep_going(self._t):
                    break
                message = solver.step()
                if solver.status == "failed":
                    return rows, f"{self._method} failed: {message}"
                t_old, self._t, self._y = self._t, float(solver.t), solver.y.copy()
                if grid is not None and i < len(grid) and grid[i] <= self._t:
                    j = int(np.searchsorted(grid, self._t, side="right"))
                    dense = solver.dense_output()
                    rows.extend(np.atleast_2d(dense(grid[i:j]).T))
                    i = j
                if not np.all(np.isfinite(self._y)):
                    return rows, f"{self._method} failed: non-finite state at t = {t_old:g} s"
        finally:
            self._count()
        return rows, None

    def sample(
        self, grid: np.ndarray, keep_going: KeepGoing | None = None
    ) -> tuple[np.ndarray, str | None]:
        rows, err = self._march(float(grid[-1]), grid, keep_going)
        out = np.array(rows) if rows else np.empty((0, len(self._y)))
        return out[: len(grid)], err

    def advance(self, t: float, keep_going: KeepGoing | None = None) -> str | None:
        if t <= self._t:
            return None
        _, err = self._march(t, None, keep_going)
        return err

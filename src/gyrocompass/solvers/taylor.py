"""heyoka's adaptive Taylor integrator, compiled once per system shape and tolerance.

The scalar integrator (``taylor_adaptive``) and the batch integrator
(``taylor_adaptive_batch``, several scenarios in the SIMD lanes of the processor, see
:mod:`gyrocompass.solvers.batch`) are compiled on first use and pooled in the process.
"""

from __future__ import annotations

import copy
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from gyrocompass.equations import System

#: Called between blocks of integrator steps (SciPy: after every step) with the time
#: reached; returning False stops the propagation there.
KeepGoing = Callable[[float], bool]

#: The work of one block of steps, in units of (elementary operation x order²) of
#: heyoka's Taylor decomposition: a block of the paper's steady system (61 operations,
#: order 18 at tol 1e-14) is then about 20 000 steps, some 20 ms on one core of a
#: 2-core Xeon (0.04-0.065 ns per unit measured for the steady and the voyage systems),
#: so that a stop request is seen well within 0.2 s even on a busy machine, while the
#: Python between blocks costs nothing measurable.
BLOCK_WORK = 4e8


def import_heyoka() -> tuple[Any, float]:
    """The heyoka module and the seconds its import took in this call (0 once loaded).

    heyoka imports SymPy: loading both takes about a second in a fresh process, which
    is reported apart from the compilation."""
    start = time.perf_counter()
    loaded = "heyoka" in sys.modules
    import heyoka as hy

    return hy, 0.0 if loaded else time.perf_counter() - start


#: (system, tolerance, number of parameters, lanes): what a compiled integrator is for;
#: ``lanes`` is 1 for the scalar integrator, the batch size for the batch integrator.
Key = tuple[System, float, int, int]


def _build(system: System, tolerance: float, n_pars: int, lanes: int) -> Any:
    """Build the symbolic system in heyoka and JIT-compile it (``lanes`` > 1: the batch
    integrator, whose states, times and parameters have a value per lane)."""
    hy, _ = import_heyoka()
    y = hy.make_vars(*system.states)
    p = [hy.par[i] for i in range(n_pars)]
    f = system.rhs(hy, hy.time, y, p)
    sys_ = list(zip(y, f, strict=True))
    if lanes == 1:
        return hy.taylor_adaptive(sys_, [0.0] * len(y), pars=[0.0] * n_pars, tol=tolerance)
    return hy.taylor_adaptive_batch(
        sys_, np.zeros((len(y), lanes)), pars=np.zeros((n_pars, lanes)), tol=tolerance
    )


# Compiled integrators of this process, per key.
_COMPILED: dict[Key, Any] = {}


_COMPILING: dict[Key, threading.Lock] = {}
_COMPILING_LOCK = threading.Lock()


def _compiled(key: Key) -> Any:
    """The compiled integrator for this key (compiled on first use, once: a thread asking
    for one being compiled waits for it)."""
    with _COMPILING_LOCK:
        key_lock = _COMPILING.setdefault(key, threading.Lock())
    with key_lock:
        if key not in _COMPILED:
            _COMPILED[key] = _build(*key)
        return _COMPILED[key]


def time_limit() -> Any:
    """heyoka's outcome for a propagation that reached its end time."""
    hy, _ = import_heyoka()
    return hy.taylor_outcome.time_limit


def step_limit() -> Any:
    """heyoka's outcome for a propagation that took its ``max_steps``."""
    hy, _ = import_heyoka()
    return hy.taylor_outcome.step_limit


def block_steps(ta: Any) -> int:
    """Steps per propagation call for the integrator ``ta`` (see :data:`BLOCK_WORK`):
    fixed by the system's decomposition and order, not by the clock, so that the
    blocks, and with them the results, are the same on every run."""
    return max(1, int(BLOCK_WORK / (len(ta.decomposition) * ta.order**2)))


# Steps per block of the integrators compiled for each key (reading the decomposition
# takes a millisecond or more: once per key).
_BLOCKS: dict[Key, int] = {}


def key_block_steps(key: Key) -> int:
    """:func:`block_steps` of the integrator compiled for ``key``."""
    if key not in _BLOCKS:
        _BLOCKS[key] = block_steps(_compiled(key))
    return _BLOCKS[key]


def integrator(system: System, tolerance: float, n_pars: int, lanes: int = 1) -> tuple[Any, float]:
    """A fresh copy of the compiled integrator and the time it took to get it."""
    start = time.perf_counter()
    ta = copy.deepcopy(_compiled((system, tolerance, n_pars, lanes)))
    return ta, time.perf_counter() - start


# Copies handed back by finished runs, per key.  Copying reloads the compiled code
# (about 2 ms) and its first steps run on cold memory, so a sweep of many short runs
# reuses them.  A copy in use is never in the pool, so
# simultaneous or nested runs (threads, a simulation inside a progress callback) each
# get their own.
_POOL: dict[Key, list[Any]] = {}
_POOL_LOCK = threading.Lock()


def checkout(key: Key) -> tuple[Any, float, str]:
    """An integrator for ``key``, the seconds it took, and ``"compiled"`` (JIT
    compilation in this call) or ``"cached"`` (a copy of one compiled earlier)."""
    start = time.perf_counter()
    with _POOL_LOCK:
        free = _POOL.get(key)
        ta = free.pop() if free else None
    source = "cached" if ta is not None or key in _COMPILED else "compiled"
    if ta is None:
        ta, _ = integrator(*key)
    return ta, time.perf_counter() - start, source


def checkin(key: Key, ta: Any) -> None:
    """Hand back an integrator from :func:`checkout` for reuse (every use sets its time,
    state and parameters first, and heyoka's steps depend on those alone)."""
    with _POOL_LOCK:
        _POOL.setdefault(key, []).append(ta)


@dataclass(frozen=True)
class Propagation:
    """What a propagation in blocks did.

    Attributes
    ----------
    outcome
        heyoka's outcome of the last block: ``time_limit`` when the end was reached,
        ``step_limit`` when ``keep_going`` stopped it, otherwise a failure.
    steps
        Steps taken over all blocks.
    rows
        The states on the grid's times reached (:func:`propagate_grid`; empty for
        :func:`propagate_until`).
    """

    outcome: Any
    steps: int
    rows: np.ndarray


def propagate_until(
    ta: Any, t: float, block: int, keep_going: KeepGoing | None = None
) -> Propagation:
    """``ta.propagate_until(t)`` a block of ``block`` steps (:func:`block_steps`) at a
    time, asking ``keep_going`` between blocks.  A block ends where its last step ends,
    so the steps are exactly those of one call."""
    steps = 0
    while True:
        res = ta.propagate_until(t, max_steps=block)
        steps += int(res[3])
        outcome = time_limit() if res[0] == step_limit() and ta.time == t else res[0]
        if outcome != step_limit() or (keep_going is not None and not keep_going(ta.time)):
            return Propagation(outcome, steps, np.empty((0, len(ta.state))))


def propagate_grid(
    ta: Any, grid: np.ndarray, block: int, keep_going: KeepGoing | None = None
) -> Propagation:
    """``ta.propagate_grid(grid)`` (``grid[0]`` the current time) a block of ``block``
    steps (:func:`block_steps`) at a time, asking ``keep_going`` between blocks.  A block
    ends where its last step ends; the next one starts there (a grid propagation must
    start on its first time: the time reached, rounded to a double, whose sample is
    dropped), so the steps are those of one call up to that rounding."""
    steps = 0
    rows: list[np.ndarray] = []
    done = 0
    todo, resumed = grid, False  # resumed: todo[0] is the time reached, not a sample
    while True:
        res = ta.propagate_grid(todo, max_steps=block)
        steps += int(res[3])
        out = np.asarray(res[-1])
        rows.append(out[1:] if resumed else out)
        done += len(rows[-1])
        if res[0] not in (time_limit(), step_limit()):
            break
        if done == len(grid):  # the last block may also end on its step limit
            return Propagation(time_limit(), steps, np.concatenate(rows))
        now = float(ta.time)
        if keep_going is not None and not keep_going(now):
            break
        rest = grid[done:]
        resumed = bool(rest[0] > now)
        todo = np.concatenate([[now], rest]) if resumed else rest
    return Propagation(res[0], steps, np.concatenate(rows))


class TaylorStepper:
    """Propagate one segment after another, sampling on a grid.

    heyoka propagates a block of :func:`block_steps` steps at a time, with no Python
    inside a block (:func:`propagate_grid`, :func:`propagate_until`); ``keep_going`` is
    asked between blocks.

    After a failed propagation heyoka may leave its time as NaN; :attr:`time` then
    reports the last time at which the solution was still known (the last finite
    sample, or where the failed call began).  A propagation stopped by ``keep_going``
    ends at the end of the last block taken: :attr:`time` and :attr:`state` are there.
    """

    name = "taylor"

    def __init__(self, system: System, tolerance: float, n_pars: int) -> None:
        _, self.import_time = import_heyoka()
        self._key: Key = (system, tolerance, n_pars, 1)
        self._ta, self.setup_time, self.setup = checkout(self._key)
        self._n = len(system.states)
        self._block = key_block_steps(self._key)
        self.steps = 0
        self._stopped_at: float | None = None
        self._closed = False

    def close(self) -> None:
        """Hand the integrator back for reuse; the stepper must not be used after this.
        (Every use starts with :meth:`reset`, which sets time, state and parameters,
        and heyoka's step sizes depend on those alone, so reuse changes no result.)"""
        if not self._closed:
            self._closed = True
            checkin(self._key, self._ta)
            del self._ta

    def reset(self, t0: float, y0: list[float], pars: list[float]) -> None:
        self._ta.time = t0
        self._ta.state[:] = y0
        self._ta.pars[:] = pars
        self._stopped_at = None

    def set_pars(self, pars: list[float], t_end: float | None = None) -> None:
        """New parameters from the current time (``t_end``, the segment's end, is not
        needed: heyoka's steps do not depend on it)."""
        self._ta.pars[:] = pars

    @property
    def time(self) -> float:
        if self._stopped_at is not None:
            return self._stopped_at
        return float(self._ta.time)

    @property
    def state(self) -> np.ndarray:
        return np.array(self._ta.state)

    def _failed(self, outcome: Any, reached: float) -> str:
        self._stopped_at = reached
        return f"heyoka stopped with outcome {outcome}"

    def sample(
        self, grid: np.ndarray, keep_going: KeepGoing | None = None
    ) -> tuple[np.ndarray, str | None]:
        """States on ``grid`` (which starts at or after the current time); fewer rows if
        ``keep_going`` stopped the propagation."""
        if grid[0] > self._ta.time:
            err = self.advance(float(grid[0]), keep_going)
            if err or float(self._ta.time) < grid[0]:
                return np.empty((0, self._n)), err
        start = float(self._ta.time)
        if len(grid) <= 2:  # the start and the end: no dense output needed
            return self._ends(grid, keep_going)
        run = propagate_grid(self._ta, grid, self._block, keep_going)
        self.steps += run.steps
        out = run.rows
        if run.outcome not in (time_limit(), step_limit()):
            finite = np.all(np.isfinite(out), axis=1) if len(out) else np.ones(0, dtype=bool)
            good = len(finite) if finite.all() else int(np.argmin(finite))
            reached = float(grid[good - 1]) if good else start
            return out[:good], self._failed(run.outcome, reached)
        return out, None

    def _ends(
        self, grid: np.ndarray, keep_going: KeepGoing | None
    ) -> tuple[np.ndarray, str | None]:
        """States on a grid of the current time and at most one more, by
        ``propagate_until``: a grid propagation would prepare the dense output of every
        step (some percent of a step's time) for no sample in between."""
        rows = [self.state]
        if len(grid) == 2:
            err = self.advance(float(grid[1]), keep_going)
            if err:
                return np.array(rows), err
            if float(self._ta.time) == grid[1]:
                rows.append(self.state)
        return np.array(rows), None

    def advance(
        self, t: float, keep_going: KeepGoing | None = None, block: int | None = None
    ) -> str | None:
        """Propagate to ``t`` (or until ``keep_going``, asked every ``block`` steps,
        default :func:`block_steps`, stops it)."""
        start = float(self._ta.time)
        run = propagate_until(self._ta, t, block or self._block, keep_going)
        self.steps += run.steps
        if run.outcome not in (time_limit(), step_limit()):
            now = float(self._ta.time)
            finite = np.isfinite(now) and bool(np.all(np.isfinite(self._ta.state)))
            return self._failed(run.outcome, now if finite else start)
        return None

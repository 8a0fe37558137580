"""The worker side of a stability chart: the processes that compile the variational
system once and evaluate grid points, the pool that keeps them fed, and the bisection of
the chart's stable/unstable edges.
"""

from __future__ import annotations

import math
import multiprocessing
import os
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass._processes import end_workers, worker_setup
from gyrocompass.analysis.stability.checkpoint import (
    FAILED,
    NO_PERIODIC_MOTION,
    NOT_COMPUTED,
    STABLE,
    UNDECIDED,
    UNSTABLE,
)
from gyrocompass.analysis.stability.monodromy import FloquetError, FloquetResult
from gyrocompass.analysis.stability.periodic import Excitation, PeriodicSystem
from gyrocompass.analysis.stability.regions import Boundary
from gyrocompass.analysis.stability.slow import SlowAnalysis

#: Points per task handed to a worker.
CHUNK = 16
LOCAL_CHUNK = 4  # in this process: progress (and Ctrl-C) seen every few points
# Tasks waiting per worker: the pool is kept fed while the points not yet handed out
# stay indices into the chart's arrays, not queued Python objects.
IN_FLIGHT = 2

#: A batch of evaluated points,
#: ``(i, j, (code, multipliers, rho, exponent, margin, exponent error))``.
Store = Callable[[list[tuple[int, int, tuple]]], None]

_WORKER: dict[str, Any] = {}


def _worker_init(
    template: PeriodicSystem, tolerance: float, slow: SlowAnalysis | None = None
) -> None:
    _WORKER["system"] = template
    _WORKER["slow"] = slow
    # The slow analysis's flows (the reduced model's, or the full equations' for the
    # scaled route), else the full equations' variational flow.
    _WORKER["flows"] = (template.flow(tolerance),) if slow is None else slow.flows(template)


def _pool_worker_init(
    parent: int, template: PeriodicSystem, tolerance: float, slow: SlowAnalysis | None
) -> None:
    """A worker process of the chart: stops with the chart's process (it leaves the
    signals to it), then is set up as :func:`_worker_init`."""
    worker_setup(parent)
    _worker_init(template, tolerance, slow)


def _evaluate(system: PeriodicSystem, flows: tuple[Any, ...], nu: float, amp: float) -> tuple:
    ps = system.with_excitation(Excitation(system.axis, amp, nu))
    slow: SlowAnalysis | None = _WORKER.get("slow")
    failed = (FAILED, np.full(4, np.nan + 0j), math.nan, math.nan, math.nan, math.nan)
    try:
        if slow is not None:
            return _slow_cell(slow.analyse(ps, flows))
        res: FloquetResult = ps.floquet(flows[0])
    except FloquetError:
        return failed
    code = STABLE if res.stable else (UNSTABLE if res.converged else NO_PERIODIC_MOTION)
    rho = res.spectral_radius
    error = math.log1p(res.margin / rho) / res.period
    return (code, res.multipliers, rho, res.largest_exponent, res.margin, error)


_SLOW_CODES = {"stable": STABLE, "unstable": UNSTABLE, "undecided": UNDECIDED}


def _slow_cell(res: Any) -> tuple:
    """A chart cell of a slow analysis: the real instrument's exponent and error bar,
    its north-seeking pair (the nutation pair's multipliers are not computed: NaN), and
    the error bar as a margin on :math:`\rho`."""
    code = _SLOW_CODES.get(res.verdict, NO_PERIODIC_MOTION)
    mu = np.full(4, np.nan + 0j)
    mu[:2] = res.multipliers
    rho = res.spectral_radius
    margin = rho * math.expm1(res.exponent_error * res.period)
    return (code, mu, rho, res.largest_exponent, margin, res.exponent_error)


def _work(points: list[tuple[int, int, float, float]]) -> list[tuple[int, int, tuple]]:
    system, flows = _WORKER["system"], _WORKER["flows"]
    return [(i, j, _evaluate(system, flows, nu, amp)) for i, j, nu, amp in points]


def _bisect_work(task: tuple[float, float, float, float]) -> tuple[float, float, float, int]:
    """Bisect between a stable and an unstable frequency at one amplitude."""
    amp, stable_nu, unstable_nu, tol = task
    system, flows = _WORKER["system"], _WORKER["flows"]
    n = 0
    while abs(unstable_nu - stable_nu) > tol:
        mid = 0.5 * (stable_nu + unstable_nu)
        code = _evaluate(system, flows, mid, amp)[0]
        n += 1
        if code == STABLE:
            stable_nu = mid
        else:
            unstable_nu = mid
    return amp, stable_nu, unstable_nu, n


def _tasks(
    verdicts: NDArray[np.int64], freqs: NDArray[np.float64], amps: NDArray[np.float64], size: int
) -> Iterator[list[tuple[int, int, float, float]]]:
    """The cells not computed yet, ``size`` at a time, as ``(i, j, nu, amplitude)``,
    made as they are asked for (a row of the grid at a time)."""
    batch: list[tuple[int, int, float, float]] = []
    for i in range(len(amps)):
        for j in np.flatnonzero(verdicts[i] == NOT_COMPUTED):
            batch.append((i, int(j), float(freqs[j]), float(amps[i])))
            if len(batch) == size:
                yield batch
                batch = []
    if batch:
        yield batch


def compute_here(
    template: PeriodicSystem,
    tolerance: float,
    slow: SlowAnalysis | None,
    verdicts: NDArray[np.int64],
    freqs: NDArray[np.float64],
    amps: NDArray[np.float64],
    store: Store,
) -> None:
    """Evaluate the cells not computed yet in this process, handing each batch to ``store``."""
    _worker_init(template, tolerance, slow)
    for points in _tasks(verdicts, freqs, amps, LOCAL_CHUNK):
        store(_work(points))


def start_pool(
    template: PeriodicSystem, tolerance: float, slow: SlowAnalysis | None, workers: int
) -> ProcessPoolExecutor:
    """A pool of ``workers`` processes, each set up with the compiled system."""
    # Compile here, then fork: the workers inherit the imported modules and the
    # compiled code (a fresh interpreter would spend seconds importing heyoka
    # and compiling, per worker).  Without fork, they start afresh.
    if slow is None:
        template.flow(tolerance)
    else:
        slow.flows(template)
    method = "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"
    return ProcessPoolExecutor(
        max_workers=workers,
        mp_context=multiprocessing.get_context(method),
        initializer=_pool_worker_init,
        initargs=(os.getpid(), template, tolerance, slow),
    )


def compute_pooled(
    pool: ProcessPoolExecutor,
    workers: int,
    verdicts: NDArray[np.int64],
    freqs: NDArray[np.float64],
    amps: NDArray[np.float64],
    store: Store,
) -> None:
    """Evaluate the cells not computed yet on ``pool``, handing each batch to ``store``
    as it comes back."""
    tasks = _tasks(verdicts, freqs, amps, CHUNK)
    futures: set[Future[Any]] = set()
    while True:
        # A few tasks per worker at a time: memory does not grow with the grid.
        for points in tasks:
            futures.add(pool.submit(_work, points))
            if len(futures) >= IN_FLIGHT * workers:
                break
        if not futures:
            break
        finished, futures = wait(futures, return_when=FIRST_COMPLETED)
        for fut in finished:
            store(fut.result())


def stop_pool(pool: ProcessPoolExecutor, ended: bool) -> None:
    """Shut ``pool`` down: waiting for it if the chart ended, at once if it was stopped."""
    if ended:
        pool.shutdown(wait=True)
    else:  # stop now: the points under way are lost, those sent back are kept
        end_workers(pool)


def refine_edges(
    verdicts: NDArray[np.int64],
    freqs: NDArray[np.float64],
    amps: NDArray[np.float64],
    tol: float,
    pool: ProcessPoolExecutor | None,
) -> tuple[Boundary, ...]:
    """Bisect every stable/unstable pair of neighbouring cells along the frequency axis."""
    tasks = []
    for i in range(len(amps)):
        for j in range(len(freqs) - 1):
            a, b = verdicts[i, j], verdicts[i, j + 1]
            if {int(a), int(b)} == {STABLE, UNSTABLE}:
                s, u = (freqs[j], freqs[j + 1]) if a == STABLE else (freqs[j + 1], freqs[j])
                tasks.append((float(amps[i]), float(s), float(u), tol))
    if pool is None:  # this process was set up by the chart itself
        results = [_bisect_work(t) for t in tasks]
    else:
        results = list(pool.map(_bisect_work, tasks))
    return tuple(Boundary(a, 0.5 * (s + u), s, u, n) for a, s, u, n in results)

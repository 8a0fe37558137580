"""Many scenarios at once: heyoka's batch integrator, one scenario per SIMD lane.

heyoka's ``taylor_adaptive_batch`` integrates the same system for ``lanes`` sets of
initial states and runtime parameters (``par[]``) together, in the vector registers of
the processor.  Scenarios can share a batch when they integrate the same system shape
(:class:`~gyrocompass.equations.System`) at the same tolerance, on the same output grid
and with their voyage's segments ending at the same times: the parameters (instrument,
Earth, base motion, each segment's speed and course rates) and the initial states may
differ lane by lane.

Each lane takes its own adaptive steps, so a scenario's result does not depend on the
scenarios beside it.  It is not bit for bit the scalar integrator's: the vector code
evaluates the elementary functions (sin, cos) with its own rounding, so a batch result
and :func:`~gyrocompass.solvers.simulate` differ by rounding errors carried along the
run, far inside the integrator's tolerance (see :func:`simulate_batch`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Hashable, Sequence
from typing import Any

import numpy as np

from gyrocompass.equations import System
from gyrocompass.model import InputError, Scenario, Segment
from gyrocompass.solvers._grid import RegularTimes
from gyrocompass.solvers._run import keep_stride, trajectory
from gyrocompass.solvers.simulate import CHUNK, _Recorder, output_columns, simulate
from gyrocompass.solvers.taylor import (
    Key,
    checkin,
    checkout,
    import_heyoka,
    key_block_steps,
    step_limit,
    time_limit,
)
from gyrocompass.solvers.trajectory import Trajectory


def recommended_lanes() -> int:
    """The batch size heyoka recommends for this processor (``recommended_simd_size``:
    the doubles in one vector register, e.g. 4 with AVX2, 8 with AVX-512)."""
    hy, _ = import_heyoka()
    return int(hy.recommended_simd_size())


def batch_key(scenario: Scenario) -> Hashable | None:
    """What scenarios sharing a batch must have in common (None: it cannot be batched).

    The exact model integrated by heyoka (``simulation.solver = "taylor"``), the system
    shape and its number of parameters, the tolerance, the duration and output step, and
    the times at which the voyage's segments end.
    """
    settings = scenario.simulation
    if settings.solver != "taylor":
        return None
    system = System.of(scenario)
    ends = tuple(seg.end for seg in scenario.base.segments(settings.duration))
    n_pars = system.n_parameters(scenario)
    return (system, settings.tolerance, n_pars, settings.duration, settings.step(), ends)


def simulate_batch(
    scenarios: Sequence[Scenario], *, lanes: int | None = None, keep: int | None = None
) -> list[Trajectory]:
    """:func:`~gyrocompass.solvers.simulate` of every scenario, several at a time in
    heyoka's batch integrator where they can share one.

    Parameters
    ----------
    scenarios
        The scenarios, integrated with their own ``[simulation]`` settings and the exact
        model.
    lanes
        Scenarios per batch (default: :func:`recommended_lanes`); 1 integrates each one
        with :func:`~gyrocompass.solvers.simulate`.
    keep
        As for :func:`~gyrocompass.solvers.simulate`: at most about this many samples
        kept per trajectory (``stats`` covers them all).

    Returns
    -------
    list of Trajectory
        One per scenario, in order.  Scenarios with the same :func:`batch_key` are
        integrated ``lanes`` at a time, in their order (a last, smaller batch is filled
        with copies of its first scenario, whose results are dropped); a scenario that
        shares its key with no other, or whose lane does not complete (a non-finite
        state), is integrated by :func:`~gyrocompass.solvers.simulate`, so a failed run
        has the scalar run's message; the other lanes of its batch are integrated again
        in a batch without it.  A
        batch trajectory's ``wall_time`` is the batch's integration time divided by the
        scenarios in it.

    Notes
    -----
    Both integrators keep the local error of every step below the tolerance
    :math:`\\varepsilon` relative to the state, and each lane steps as the scalar
    integrator would from the same numbers; the two results differ by the rounding of
    the vector elementary functions, carried along the run.  Measured on the paper's
    example, the final states of 0.05 s runs (about 150 steps) agree to 3e-15 of their
    scale; the tests hold them to :math:`2 n_{steps}\\varepsilon` (twice the global error
    either integrator may make).  The step counts were equal in those runs.  A
    ``KeyboardInterrupt`` (Ctrl-C) is seen between blocks of steps
    (:func:`~gyrocompass.solvers.taylor.block_steps`) and between chunks of the output
    grid, and propagates: nothing is returned.
    """
    n_lanes = recommended_lanes() if lanes is None else lanes
    if isinstance(n_lanes, bool) or not isinstance(n_lanes, int) or n_lanes < 1:
        raise InputError(f"lanes must be a whole number of at least 1; got {lanes!r}")
    for sc in scenarios:  # every one before any work
        sc.base.check_track(sc.simulation.duration, sc.earth.radius)
    out: list[Trajectory | None] = [None] * len(scenarios)
    groups: dict[Hashable, list[int]] = {}
    for i, sc in enumerate(scenarios):
        key = batch_key(sc) if n_lanes > 1 else None
        if key is None:
            out[i] = simulate(sc, keep=keep)
        else:
            groups.setdefault(key, []).append(i)
    for members in groups.values():
        for first in range(0, len(members), n_lanes):
            pending = members[first : first + n_lanes]
            while len(pending) > 1:
                done, culprits = _integrate([scenarios[i] for i in pending], n_lanes, keep)
                if done is not None:
                    for i, tr in zip(pending, done, strict=True):
                        out[i] = tr
                    pending = []
                elif not culprits:  # no lane to blame: all of them one by one
                    break
                else:  # the others again, without the failed lanes (computed below)
                    pending = [i for k, i in enumerate(pending) if k not in culprits]
            for i in pending:
                out[i] = simulate(scenarios[i], keep=keep)
    # The failed lanes one by one: the scalar run, its own message and samples.
    return [
        tr if tr is not None else simulate(sc, keep=keep)
        for tr, sc in zip(out, scenarios, strict=True)
    ]


class _Lanes:
    """A batch integrator, its lanes' step counts and which lanes went wrong."""

    def __init__(self, ta: Any, lanes: int, block: int) -> None:
        self.ta = ta
        self.steps = np.zeros(lanes, dtype=np.int64)
        self.failed = np.zeros(lanes, dtype=bool)
        self._ok = (time_limit(), step_limit())
        self._block = block

    def _check(self, target: float, out: np.ndarray | None = None) -> bool:
        """Count the last propagation's steps; True if every lane reached ``target``
        with finite states.  A lane whose outcome is an error, or that reached the
        target with states not finite, has failed.  (When one lane fails heyoka may
        stop the whole batch: the others then report the time limit while their time
        has not moved and their samples are NaN; they have not failed, only stopped.)"""
        reached = np.array(self.ta.time) == target
        finite = np.all(np.isfinite(np.array(self.ta.state)), axis=0)
        if out is not None and not np.isfinite(out).all():  # per lane only if needed: slow
            finite &= np.all(np.isfinite(out), axis=(0, 1))
        for j, (outcome, _, _, n_steps) in enumerate(self.ta.propagate_res):
            self.steps[j] += int(n_steps)
            self.failed[j] |= outcome not in self._ok or bool(reached[j] and not finite[j])
        return not self.failed.any() and bool(reached.all() and finite.all())

    def until(self, t: float) -> bool:
        """Propagate every lane to ``t``, a block of steps at a time (a Ctrl-C's
        ``KeyboardInterrupt`` is raised between blocks; each lane's block ends where its
        step ends, so the steps are those of one call)."""
        while True:
            self.ta.propagate_until(t, max_steps=self._block)
            if self._check(t):
                return True
            outcomes = [res[0] for res in self.ta.propagate_res]
            if self.failed.any() or step_limit() not in outcomes:
                return False

    def grid(self, pts: np.ndarray) -> np.ndarray | None:
        """States on the times ``pts`` (all lanes, the first the current time),
        ``(len(pts), n_states, lanes)``; None if a lane went wrong.  A grid of more than
        the two ends is one propagation (a Ctrl-C is seen when it returns)."""
        if len(pts) <= 2:  # the start and the end: propagated in blocks, as until()
            rows = [np.array(self.ta.state)]
            if len(pts) == 2:
                if not self.until(float(pts[1])):
                    return None
                rows.append(np.array(self.ta.state))
            return np.array(rows)
        lanes = len(self.steps)
        _, out = self.ta.propagate_grid(np.repeat(pts[:, None], lanes, axis=1))
        states = np.asarray(out)
        return states if self._check(float(pts[-1]), states) else None


def _start(
    ta: Any, system: System, filled: list[Scenario], t_end: float, n_segments: int
) -> list[np.ndarray]:
    """Set every lane of ``ta`` to its initial state at 0; each segment's parameters, one
    column a lane (its own speed and course rates)."""
    ta.set_time(0.0)
    ta.state[:] = np.array([system.initial_state(sc) for sc in filled]).T
    plans = [
        [system.parameters(sc, g.speed_rate, g.course_rate) for g in sc.base.segments(t_end)]
        for sc in filled
    ]
    return [np.array([plan[k] for plan in plans]).T for k in range(n_segments)]


def _march(
    run: _Lanes,
    pars: list[np.ndarray],
    segments: Sequence[Segment],
    grid: RegularTimes,
    columns: list[Callable[[np.ndarray], np.ndarray]],
    recorders: list[_Recorder],
) -> float | None:
    """Propagate all lanes segment by segment, the output grid a chunk at a time, into
    ``recorders``; the time reached, or None as soon as a lane goes wrong."""
    now = 0.0
    for k, seg in enumerate(segments):
        last = k == len(segments) - 1
        run.ta.pars[:] = pars[k]
        lo = grid.first(now, inclusive=True)
        hi = grid.n if last else grid.first(seg.end, inclusive=True)
        for i in range(lo, hi, CHUNK):
            pts = grid.times(i, min(i + CHUNK, hi))
            if pts[0] > now and not run.until(float(pts[0])):
                return None
            states = run.grid(pts)
            if states is None:
                return None
            now = float(pts[-1])
            for j, recorder in enumerate(recorders):
                recorder.add(pts, columns[j](states[:, :, j]))
        if not last:
            if not run.until(seg.end):
                return None
            now = seg.end
    return now


def _integrate(
    group: list[Scenario], lanes: int, keep: int | None
) -> tuple[list[Trajectory] | None, set[int]]:
    """One batch: the trajectories of ``group`` (at most ``lanes`` scenarios with one
    :func:`batch_key`), or None and the positions in ``group`` of the lanes that
    failed, as soon as a lane goes wrong.

    The same sequence of propagations as :func:`~gyrocompass.solvers.simulate` makes
    (segment by segment, the output grid a chunk at a time), for all lanes at once.
    """
    _, import_time = import_heyoka()
    first = group[0]
    settings = first.simulation
    system = System.of(first)
    t_end = settings.duration
    segments = first.base.segments(t_end)
    grid = RegularTimes(t_end, settings.step())
    stride = keep_stride(grid.n, keep)
    filled = group + [first] * (lanes - len(group))  # padding: copies of the first
    key: Key = (system, settings.tolerance, system.n_parameters(first), lanes)
    ta, setup_time, setup = checkout(key)
    run = _Lanes(ta, lanes, key_block_steps(key))

    def culprits() -> set[int]:
        return {int(j) if j < len(group) else 0 for j in np.flatnonzero(run.failed)}

    try:
        pars = _start(ta, system, filled, t_end, len(segments))
        columns = [output_columns(sc, system) for sc in group]
        recorders = [_Recorder(7 + system.liquid, stride, None) for _ in group]
        start = time.perf_counter()
        now = _march(run, pars, segments, grid, columns, recorders)
        if now is None:
            return None, culprits()
        wall = (time.perf_counter() - start) / len(group)
    finally:
        checkin(key, ta)
    result = [
        trajectory(
            *recorder.arrays(),
            recorder.stats(),
            scenario=sc,
            solver="taylor",
            tolerance=settings.tolerance,
            steps=int(run.steps[j]),
            wall_time=wall,
            setup_time=setup_time,
            status="completed",
            message="completed",
            t_reached=now,
            import_time=import_time,
            setup=setup,
            stride=stride,
            model="exact",
            model_reason="exact model as requested",
        )
        for j, (sc, recorder) in enumerate(zip(group, recorders, strict=True))
    ]
    return result, set()

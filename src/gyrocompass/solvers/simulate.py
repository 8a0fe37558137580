"""One entry point for the exact (numerical) solution: :func:`simulate`."""

from __future__ import annotations

import math
import signal
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import replace
from types import FrameType

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gyrocompass.equations import System
from gyrocompass.model import Scenario, SimulationSettings
from gyrocompass.solvers._grid import GivenTimes, RegularTimes, sample_times
from gyrocompass.solvers._run import (
    RunEnd,
    interrupted_message,
    keep_stride,
    run_settings,
    stopped_message,
    trajectory,
)
from gyrocompass.solvers.averaged import simulate_averaged
from gyrocompass.solvers.model_choice import ModelChoice, check_model, choose_model
from gyrocompass.solvers.reference import ScipyStepper
from gyrocompass.solvers.taylor import TaylorStepper
from gyrocompass.solvers.trajectory import SampleStats, Status, Trajectory

Progress = Callable[[float, float], None]
#: ``sink(t, states)``: every chunk of samples as soon as it is computed; ``states`` is
#: ``(n, 7)``: α, β, α̇, β̇ (rad, rad/s), latitude (rad), speed (m/s), course (rad), then
#: a liquid ballistic's imbalance (``(n, 8)``) when the instrument has one.
Sink = Callable[[NDArray[np.float64], NDArray[np.float64]], None]

# Samples handed to the integrator at a time (the size of what a sink receives).
CHUNK = 2000
# Wall-clock seconds between progress reports from inside a long chunk.
PROGRESS_INTERVAL = 0.2


def _stepper(
    scenario: Scenario, system: System, solver: str, tolerance: float
) -> TaylorStepper | ScipyStepper:
    if solver == "taylor":
        return TaylorStepper(system, tolerance, system.n_parameters(scenario))
    return ScipyStepper(solver, system, tolerance)


def count_samples(duration: float, output_step: float) -> int:
    """Number of output samples of a run (the grid of :func:`simulate`), without making it."""
    return RegularTimes(duration, output_step).n


class _Recorder:
    """Collects the samples: all of them, or every ``stride``-th plus the last when a
    sink takes them all; keeps the figures of :class:`SampleStats` over every one."""

    def __init__(self, n_cols: int, stride: int, sink: Sink | None) -> None:
        self.stride, self.sink = stride, sink
        self.kept_t: list[np.ndarray] = []
        self.kept: list[np.ndarray] = []
        self.n = 0
        self.max_alpha = self.max_beta = -math.inf
        self.last: tuple[float, np.ndarray] | None = None
        self.n_cols = n_cols

    def add(self, t: np.ndarray, rows: np.ndarray) -> None:
        if not len(rows):
            return
        if self.sink is not None:
            self.sink(t, rows)
        idx = np.arange(self.n, self.n + len(rows))
        keep = idx % self.stride == 0
        self.kept_t.append(t[keep])
        self.kept.append(rows[keep])
        self.n += len(rows)
        self.max_alpha = max(self.max_alpha, float(np.max(np.abs(rows[:, 0]))))
        self.max_beta = max(self.max_beta, float(np.max(np.abs(rows[:, 1]))))
        self.last = (float(t[-1]), rows[-1])

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        if not self.kept:
            return np.empty(0), np.empty((0, self.n_cols))
        t, data = np.concatenate(self.kept_t), np.concatenate(self.kept)
        if self.last is not None and t[-1] != self.last[0]:
            t, data = np.append(t, self.last[0]), np.vstack([data, self.last[1]])
        return t, data

    def stats(self) -> SampleStats:
        has = self.n > 0
        return SampleStats(self.n, self.max_alpha if has else None, self.max_beta if has else None)


class _StopRequest:
    """Set by a signal handler, by ``stop`` or by a ``KeyboardInterrupt`` of a callback."""

    def __init__(self, external: threading.Event | None) -> None:
        self.external = external
        self.signum: int | None = None
        self.flag = False

    def __bool__(self) -> bool:
        return self.flag or (self.external is not None and self.external.is_set())

    def handler(self, signum: int, frame: FrameType | None) -> None:
        self.flag, self.signum = True, signum
        if self.external is not None:  # the caller sees the stop, also after the run
            self.external.set()


@contextmanager
def _signals_request_stop(request: _StopRequest, signums: Sequence[int]) -> Iterator[None]:
    """While integrating, the given signals set ``request`` instead of acting at once
    (Python runs signal handlers in the main thread only: elsewhere, nothing changes)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, request.handler) for s in signums}
    try:
        yield
    finally:
        for s, old in previous.items():
            signal.signal(s, old)


def simulate(
    scenario: Scenario,
    *,
    duration: float | None = None,
    output_step: float | None = None,
    solver: str | None = None,
    tolerance: float | None = None,
    progress: Progress | None = None,
    sink: Sink | None = None,
    keep: int | None = None,
    stop: threading.Event | None = None,
    stop_signals: Sequence[int] = (),
    model: str = "exact",
    times: ArrayLike | None = None,
) -> Trajectory:
    """Integrate the full nonlinear equations of motion over the scenario's voyage.

    Parameters
    ----------
    scenario
        Instrument, Earth, base motion, initial state and default settings.
    duration, output_step, solver, tolerance
        Override the scenario's :class:`~gyrocompass.model.SimulationSettings`.
        ``solver`` is ``"taylor"`` (heyoka, default), ``"dop853"`` or ``"radau"`` (SciPy).
    progress
        Called as ``progress(t, t_end)`` after every chunk of output samples and at most
        every 0.2 s of wall-clock time within one.
    sink
        Called as ``sink(t, states)`` with every chunk of samples (see :data:`Sink`) as
        soon as it is computed, e.g. to stream them to a file.
    keep
        At most about this many samples are kept in the returned trajectory (every
        ``stride``-th and the last; default: all); meant for use with ``sink``.
    stop
        An event that, once set (from another thread, or by ``sink``), stops the run
        at the end of the block of integrator steps under way (heyoka: about 20 ms of
        work; SciPy: one step).  A stop signal (``stop_signals``) sets it.
    stop_signals
        Signals (e.g. ``signal.SIGINT`` for Ctrl-C, ``signal.SIGTERM``) that, while the
        integration runs in the main thread, stop it at the end of the block under way:
        every sample up to there and the state at the stop are kept.  Signals not listed act
        as usual; a ``KeyboardInterrupt`` that reaches the integration (Ctrl-C by
        default) also ends the run as ``"interrupted"``, but loses the samples of the
        chunk under way.
    model
        ``"exact"`` (default), ``"averaged"`` (the nutation-averaged model,
        :func:`~gyrocompass.solvers.averaged.simulate_averaged`) or ``"auto"`` (the
        averaged model where :func:`~gyrocompass.solvers.averaged.choose_model`'s rule
        holds); ``Trajectory.model`` and ``model_reason`` say which ran and why.
    times
        Sample at these times (increasing, within the duration) instead of every
        output step: a long run can sample short windows far apart.

    Returns
    -------
    Trajectory
        Samples every ``output_step`` from 0 to the duration.  If the solver fails or the
        run is interrupted (a stop signal, ``stop``, or a ``KeyboardInterrupt`` raised by
        a callback), the samples computed so far are returned with ``status`` saying so
        and ``t_reached`` the time reached; an interruption by a stop signal, ``stop``
        or the progress callback also keeps the state at the step where the integrator
        stopped as the last sample.

    Notes
    -----
    The equations are :math:`M(q)\\ddot q = F(q,\\dot q,t)` as derived in
    :mod:`gyrocompass.equations.derivation` from eqs. (2), (3) and (5), with
    :math:`\\boldsymbol\\omega_0(t)` of eq. (1) following the voyage.  A stop request
    is checked between blocks of heyoka's steps
    (:func:`~gyrocompass.solvers.taylor.block_steps`: a fixed number for each system,
    about 20 ms of work, with no Python inside a block) or after every step of SciPy's
    ``OdeSolver.step``, so it takes effect within a fraction of a second whatever the
    output step.
    """
    settings = run_settings(
        scenario, duration=duration, output_step=output_step, solver=solver, tolerance=tolerance
    )
    reason = f"{check_model(model)} model as requested"
    if model != "exact":
        asked = replace(scenario, simulation=settings)
        choice = choose_model(asked, model)
        if choice.model == "averaged":
            return _averaged(asked, times, progress, choice, sink)
        reason = choice.reason
    grid = sample_times(settings, times)
    stride = keep_stride(grid.n, keep)
    run = _Run.prepare(scenario, settings, grid, stride, sink, stop, progress)
    end = _integrate(run, stop_signals)
    return _exact_trajectory(run, end, replace(scenario, simulation=settings), stride, reason)


def _averaged(
    scenario: Scenario,
    times: ArrayLike | None,
    progress: Progress | None,
    choice: ModelChoice,
    sink: Sink | None,
) -> Trajectory:
    """The averaged model's run of :func:`simulate`, its samples handed to ``sink``."""
    averaged = simulate_averaged(scenario, times=times, progress=progress, choice=choice)
    if sink is not None:
        _feed(sink, averaged)
    return averaged


def _integrate(run: _Run, stop_signals: Sequence[int]) -> RunEnd:
    """Run the integration loop, the stop signals requesting a stop meanwhile."""
    status: Status = "completed"
    message = "completed"
    start = time.perf_counter()
    lost = False
    with _signals_request_stop(run.request, stop_signals):
        try:
            run.all_segments()
        except KeyboardInterrupt:  # raised inside a chunk: its samples are lost
            status, lost = "interrupted", True
        except _SolverError as exc:
            status, message = "failed", str(exc)
        else:
            if run.request:
                status = "interrupted"
                run.record_stop()
    return RunEnd(status, message, time.perf_counter() - start, lost)


def _exact_trajectory(
    run: _Run, end: RunEnd, scenario: Scenario, stride: int, reason: str
) -> Trajectory:
    """The :class:`Trajectory` of an exact run that ended as ``end`` (its integrator
    closed)."""
    stepper, signum = run.stepper, run.request.signum
    t_reached = stepper.time
    if isinstance(stepper, TaylorStepper):
        stepper.close()
    t, data = run.recorder.arrays()
    # A SciPy solver that fails inside a chunk leaves its own time at the chunk's start;
    # a KeyboardInterrupt inside a chunk leaves the integrator past the last sample kept.
    if len(t) and (end.chunk_lost or not t_reached >= t[-1]):
        t_reached = float(t[-1])
    elif end.chunk_lost:
        t_reached = 0.0
    message = interrupted_message(signum) if end.status == "interrupted" else end.message
    settings = scenario.simulation
    return trajectory(
        t,
        data,
        run.recorder.stats(),
        scenario=scenario,
        solver=settings.solver,
        tolerance=settings.tolerance,
        steps=stepper.steps,
        wall_time=end.wall_time,
        setup_time=stepper.setup_time,
        status=end.status,
        message=stopped_message(end.status, message, t_reached, settings.duration),
        t_reached=t_reached,
        import_time=stepper.import_time,
        setup=stepper.setup,
        stop_signal=signum if end.status == "interrupted" else None,
        stride=stride,
        model="exact",
        model_reason=reason,
    )


def output_columns(scenario: Scenario, system: System) -> Callable[[np.ndarray], np.ndarray]:
    """The map from integrator states (rows) to the 7 output columns in SI, then a liquid
    ballistic's imbalance when the instrument has one."""
    ship = np.array([scenario.base.latitude, scenario.base.speed, scenario.base.course])
    radius = scenario.earth.radius

    def columns(rows: np.ndarray) -> np.ndarray:
        if system.steady or system.periodic:  # the ship's state is constant: add it
            ship_cols = np.broadcast_to(ship, (len(rows), 3))
            return np.hstack([rows[:, :4], ship_cols, rows[:, 4:]])
        out = rows.copy()
        out[:, 5] *= radius  # the integrated sixth state is v/R
        return out

    return columns


def _feed(sink: Sink, tr: Trajectory) -> None:
    """Hand ``tr``'s samples to ``sink`` chunk by chunk, as the exact model's are."""
    columns = tr.columns()
    for i in range(0, len(tr.t), CHUNK):
        part = slice(i, i + CHUNK)
        sink(tr.t[part], np.column_stack([x[part] for x in columns]))


class _Run:
    """The integration loop: segment by segment, chunk by chunk, step by step."""

    def __init__(
        self,
        stepper: TaylorStepper | ScipyStepper,
        grid: RegularTimes | GivenTimes,
        plan: list[tuple[float, list[float]]],
        recorder: _Recorder,
        columns: Callable[[np.ndarray], np.ndarray],
        request: _StopRequest,
        progress: Progress | None,
    ) -> None:
        self.stepper, self.grid, self.plan = stepper, grid, plan
        self.recorder, self.columns = recorder, columns
        self.request, self.progress = request, progress
        self._last_report = time.perf_counter()

    @classmethod
    def prepare(
        cls,
        scenario: Scenario,
        settings: SimulationSettings,
        grid: RegularTimes | GivenTimes,
        stride: int,
        sink: Sink | None,
        stop: threading.Event | None,
        progress: Progress | None,
    ) -> _Run:
        """The run of ``scenario`` with ``settings``: its integrator at the initial
        state, and each segment's end and parameter vector, ready before the clock
        starts."""
        system = System.of(scenario)
        stepper = _stepper(scenario, system, settings.solver, settings.tolerance)
        stepper.reset(0.0, system.initial_state(scenario), system.parameters(scenario))
        plan = [
            (seg.end, system.parameters(scenario, seg.speed_rate, seg.course_rate))
            for seg in scenario.base.segments(settings.duration)
        ]
        columns = output_columns(scenario, system)
        recorder = _Recorder(7 + system.liquid, stride, sink)
        return cls(stepper, grid, plan, recorder, columns, _StopRequest(stop), progress)

    def keep_going(self, t: float) -> bool:
        """Called between blocks of integrator steps (SciPy: after every step): report
        progress now and then, and stop when asked, also by that report (a signal it
        raises, or a ``KeyboardInterrupt``, is a stop request)."""
        if self.progress is not None and not self.request:
            now = time.perf_counter()
            if now - self._last_report >= PROGRESS_INTERVAL:
                self._last_report = now
                try:
                    self.progress(t, self.grid.t_end)
                except KeyboardInterrupt:
                    self.request.flag = True
        return not self.request

    def all_segments(self) -> None:
        """Floating-point overflow or an invalid operation in the right-hand side (a
        state run off to infinity) is a failure of the solution, reported as such
        rather than as an exception from deep inside SciPy."""
        try:
            with np.errstate(over="raise", invalid="raise", divide="raise"):
                self._segments()
        except (ArithmeticError, ValueError) as exc:
            if isinstance(exc, ValueError) and "math domain error" not in str(exc):
                raise
            raise _SolverError(f"non-finite values in the equations of motion ({exc})") from exc

    def _segments(self) -> None:
        stepper, grid = self.stepper, self.grid
        for k, (seg_end, pars) in enumerate(self.plan):
            last = k == len(self.plan) - 1
            stepper.set_pars(pars, seg_end)
            lo = grid.first(stepper.time, inclusive=True)
            hi = grid.n if last else grid.first(seg_end, inclusive=True)
            for i in range(lo, hi, CHUNK):
                pts = grid.times(i, min(i + CHUNK, hi))
                out, err = stepper.sample(pts, self.keep_going)
                rows = out[: len(pts)]
                if err:  # keep the finite rows before the failure
                    finite = np.all(np.isfinite(rows), axis=1)
                    rows = rows[: len(rows) if finite.all() else int(np.argmin(finite))]
                self.recorder.add(pts[: len(rows)], self.columns(rows))
                if err:
                    raise _SolverError(err)
                if self.request:
                    return
                if self.progress is not None:
                    self.progress(stepper.time, grid.t_end)
                    self._last_report = time.perf_counter()
                if self.request:
                    return
            if not last:
                err = stepper.advance(seg_end, self.keep_going)
                if err:
                    raise _SolverError(err)
                if self.request:
                    return

    def record_stop(self) -> None:
        """The state where an interrupted integrator stopped, as the last sample."""
        t, y = self.stepper.time, self.stepper.state
        last = self.recorder.last
        if math.isfinite(t) and np.all(np.isfinite(y)) and (last is None or t > last[0]):
            self.recorder.add(np.array([t]), self.columns(y[None, :]))


class _SolverError(RuntimeError):
    pass

"""One entry point for the exact (numerical) solution: :func:`simulate`."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace

import numpy as np
from numpy.typing import ArrayLike

from gyrocompass.equations import System
from gyrocompass.model import Scenario, Segment, SimulationSettings
from gyrocompass.solvers._grid import output_grid
from gyrocompass.solvers.averaged import check_model, choose_model, simulate_averaged
from gyrocompass.solvers.reference import ScipyStepper
from gyrocompass.solvers.taylor import TaylorStepper
from gyrocompass.solvers.trajectory import Status, Trajectory

Progress = Callable[[float, float], None]

# Samples handed to the integrator at a time: progress and Ctrl-C are seen between chunks.
CHUNK = 2000


def _stepper(
    scenario: Scenario, system: System, solver: str, tolerance: float
) -> TaylorStepper | ScipyStepper:
    if solver == "taylor":
        return TaylorStepper(system, tolerance, system.n_parameters(scenario))
    return ScipyStepper(solver, system, tolerance)


def simulate(
    scenario: Scenario,
    *,
    duration: float | None = None,
    output_step: float | None = None,
    solver: str | None = None,
    tolerance: float | None = None,
    progress: Progress | None = None,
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
        Called as ``progress(t, t_end)`` between chunks of output samples.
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
        run is interrupted (Ctrl-C), the samples computed so far are returned with
        ``status`` saying so and ``t_reached`` the time reached.

    Notes
    -----
    The equations are :math:`M(q)\\ddot q = F(q,\\dot q,t)` as derived in
    :mod:`gyrocompass.equations.derivation` from eqs. (2), (3) and (5), with
    :math:`\\boldsymbol\\omega_0(t)` of eq. (1) following the voyage.
    """
    base_settings = scenario.simulation
    settings = SimulationSettings(  # validates the overrides before any work
        duration=base_settings.duration if duration is None else duration,
        output_step=base_settings.output_step if output_step is None else output_step,
        solver=base_settings.solver if solver is None else solver,
        tolerance=base_settings.tolerance if tolerance is None else tolerance,
    )
    reason = f"{check_model(model)} model as requested"
    grid = output_grid(settings, times)
    if model != "exact":
        run = replace(scenario, simulation=settings)
        choice = choose_model(run, model)
        if choice.model == "averaged":
            return simulate_averaged(run, times=times, progress=progress, choice=choice)
        reason = choice.reason

    t_end = settings.duration
    segments = scenario.base.segments(t_end)

    system = System.of(scenario)
    stepper = _stepper(scenario, system, settings.solver, settings.tolerance)
    stepper.reset(0.0, system.initial_state(scenario), system.parameters(scenario))
    # Each segment's parameter vector, ready before the clock starts.
    plan = [(seg, system.parameters(scenario, seg.speed_rate, seg.course_rate)) for seg in segments]
    chunks: list[np.ndarray] = []
    status: Status = "completed"
    message = "completed"
    start = time.perf_counter()
    try:
        _run(stepper, plan, grid, chunks, t_end, progress)
    except KeyboardInterrupt:
        status, message = "interrupted", "interrupted by the user"
    except _SolverError as exc:
        status, message = "failed", str(exc)
    wall = time.perf_counter() - start
    t_reached = stepper.time
    if isinstance(stepper, TaylorStepper):
        stepper.close()

    n_states = len(system.states)
    data = np.concatenate(chunks) if chunks else np.empty((0, n_states))
    data = data[np.all(np.isfinite(data), axis=1)] if status != "completed" else data
    if len(system.states) == 4:  # the ship's state is constant: add it as columns
        ship = np.array([scenario.base.latitude, scenario.base.speed, scenario.base.course])
        data = np.hstack([data, np.broadcast_to(ship, (len(data), 3))])
    t = np.asarray(grid[: len(data)], dtype=np.float64)
    # A SciPy solver that fails inside a chunk leaves its own time at the chunk's start.
    if len(t) and not t_reached >= t[-1]:
        t_reached = float(t[-1])
    if status != "completed":
        message = f"{message}; stopped at t = {t_reached:.9g} s of {t_end:g} s"
    cols = [np.ascontiguousarray(data[:, i]) for i in range(7)]
    if len(system.states) == 7:  # the integrated sixth state is v/R
        cols[5] = cols[5] * scenario.earth.radius
    return Trajectory(
        t=t,
        alpha=cols[0],
        beta=cols[1],
        alpha_rate=cols[2],
        beta_rate=cols[3],
        latitude=cols[4],
        speed=cols[5],
        course=cols[6],
        scenario=replace(scenario, simulation=settings),
        solver=settings.solver,
        tolerance=settings.tolerance,
        steps=stepper.steps,
        wall_time=wall,
        setup_time=stepper.setup_time,
        status=status,
        message=message,
        t_reached=t_reached,
        model="exact",
        model_reason=reason,
    )


def _run(
    stepper: TaylorStepper | ScipyStepper,
    plan: list[tuple[Segment, list[float]]],
    grid: np.ndarray,
    chunks: list[np.ndarray],
    t_end: float,
    progress: Progress | None,
) -> None:
    """Integrate segment by segment, appending the samples to ``chunks``.

    Floating-point overflow or an invalid operation in the right-hand side (a state
    run off to infinity) is a failure of the solution, reported as such rather than
    as an exception from deep inside SciPy.
    """
    try:
        with np.errstate(over="raise", invalid="raise", divide="raise"):
            _segments(stepper, plan, grid, chunks, t_end, progress)
    except (ArithmeticError, ValueError) as exc:
        if isinstance(exc, ValueError) and "math domain error" not in str(exc):
            raise
        raise _SolverError(f"non-finite values in the equations of motion ({exc})") from exc


def _segments(
    stepper: TaylorStepper | ScipyStepper,
    plan: list[tuple[Segment, list[float]]],
    grid: np.ndarray,
    chunks: list[np.ndarray],
    t_end: float,
    progress: Progress | None,
) -> None:
    for k, (seg, pars) in enumerate(plan):
        stepper.set_pars(pars)
        last = k == len(plan) - 1
        mask = (grid >= stepper.time) & ((grid <= seg.end) if last else (grid < seg.end))
        pts = grid[mask]
        for i in range(0, len(pts), CHUNK):
            out, err = stepper.sample(pts[i : i + CHUNK])
            if len(out):
                chunks.append(out[: len(pts[i : i + CHUNK])])
            if err:
                raise _SolverError(err)
            if progress is not None:
                progress(stepper.time, t_end)
        if not last:
            err = stepper.advance(seg.end)
            if err:
                raise _SolverError(err)


class _SolverError(RuntimeError):
    pass

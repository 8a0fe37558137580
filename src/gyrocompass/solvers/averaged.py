"""The nutation-averaged (guiding-centre) model: the slow motion of the spin axis.

The full equations are :math:`\\ddot q = f(t, q, \\dot q)` for :math:`q = (\\alpha,
\\beta)`, with a gyroscopic part of size :math:`H/J_e` (the nutation frequency) in
:math:`\\partial f/\\partial\\dot q`.  Their slow manifold :math:`\\dot q = u(t, q)` is
invariant: :math:`f(t, q, u) = D_tu = \\partial_tu + (\\partial_qu)\\,u + \\dots` (the
ship's states move too).  Since :math:`f` is quadratic in :math:`\\dot q`,

.. math::

    f(t, q, \\dot q) = f_0 + B_0\\dot q + Q(\\dot q, \\dot q), \\qquad
    f_0 = f(t, q, 0), \\quad B_0 = \\partial f/\\partial\\dot q\\,|_{\\dot q = 0},

and one step of Newton's method on the invariance equation from the precession rates
:math:`u_a = -B_0^{-1}f_0` (the gyroscopic balance :math:`H\\times` rates = torques)
gives

.. math::

    u = u_a + B_0^{-1}\\left[D_tu_a - f(t, q, u_a)\\right],

exact up to :math:`O(\\epsilon^2)` with :math:`\\epsilon` the ratio of the slow rates
(precession, ship's manoeuvres, harmonics, the deck's oscillations) to the nutation
frequency: the two terms in
the bracket are the equatorial inertia of the precession (:math:`J_e\\ddot q`) and the
quadratic inertia terms, each :math:`O(\\epsilon)` against :math:`u_a`.  The derivatives
are taken symbolically by heyoka from the same right-hand side the exact solver
integrates (:meth:`~gyrocompass.equations.System.rhs`), so the two models share one set
of equations.

The solution of the full equations is the guiding centre :math:`q_c` on this manifold
plus the nutation, :math:`q = q_c + B_0^{-1}(\\dot q - u)` to first order (the nutation
velocity :math:`w = \\dot q - u` turns at the nutation frequency, :math:`\\dot w \\approx
B_0w`, so its displacement is :math:`B_0^{-1}w`).  The model starts from the guiding centre
of the initial state, and where a leg of the voyage begins the base acceleration jumps,
:math:`u` jumps while :math:`(q, \\dot q)` are continuous, so the guiding centre jumps by
:math:`B_0^{-1}(u^+ - u^-)`.
"""

from __future__ import annotations

import copy
import math
import time
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gyrocompass.model import Scenario, Segment
from gyrocompass.solvers._grid import output_grid
from gyrocompass.solvers._run import (
    RunEnd,
    interrupted_message,
    run_settings,
    stopped_message,
    trajectory,
)
from gyrocompass.solvers.averaged_system import (
    AVERAGED_STATE,
    Fields,
    averaged_states,
    centre_of,
    guiding_centre,
    integrator,
    voyage_system,
)
from gyrocompass.solvers.model_choice import (
    MAX_NUTATION_GROWTH,
    MAX_RATE_RATIO,
    MODELS,
    ModelChoice,
    ModelName,
    check_model,
    choose_model,
    start_nutation_growth,
)
from gyrocompass.solvers.taylor import Propagation, block_steps, propagate_grid, propagate_until
from gyrocompass.solvers.trajectory import Status, Trajectory

__all__ = [
    "AVERAGED_STATE",
    "MAX_NUTATION_GROWTH",
    "MAX_RATE_RATIO",
    "MODELS",
    "ModelChoice",
    "ModelName",
    "Progress",
    "check_model",
    "choose_model",
    "guiding_centre",
    "simulate_averaged",
    "start_nutation_growth",
]

Progress = Callable[[float, float], None]


def simulate_averaged(
    scenario: Scenario,
    *,
    duration: float | None = None,
    output_step: float | None = None,
    tolerance: float | None = None,
    progress: Progress | None = None,
    choice: ModelChoice | None = None,
    times: ArrayLike | None = None,
) -> Trajectory:
    """Integrate the nutation-averaged model over the scenario's voyage.

    Parameters
    ----------
    scenario
        Instrument, Earth, base motion, initial state and default settings.
    duration, output_step, tolerance
        Override the scenario's :class:`~gyrocompass.model.SimulationSettings`.
    progress
        Called as ``progress(t, t_end)`` after each leg of the voyage.
    choice
        How the model was chosen (default: requested explicitly).
    times
        Sample at these times instead of every output step (as
        :func:`~gyrocompass.solvers.simulate`).

    Returns
    -------
    Trajectory
        The guiding centre's angles (``alpha``, ``beta``) and its rates (``alpha_rate``,
        ``beta_rate`` = :math:`u`), with ``model = "averaged"``.  The guiding centre
        differs from the mean of the exact angles over one nutation period by the
        neglected :math:`O(\\epsilon^2)` terms; the nutation itself is left out.

    Notes
    -----
    See the module notes: the start is the guiding centre of the initial state, and
    the guiding centre jumps by :math:`B_0^{-1}(u^+ - u^-)` where a leg begins.
    """
    settings = run_settings(
        scenario, duration=duration, output_step=output_step, solver="taylor", tolerance=tolerance
    )
    scenario = replace(scenario, simulation=settings)
    if choice is None:
        choice = choose_model(scenario, "averaged")
    grid = output_grid(settings, times)
    system = voyage_system(scenario)
    n_pars = system.n_parameters(scenario)
    start = time.perf_counter()
    ta = copy.deepcopy(integrator(system, settings.tolerance, n_pars))
    fields = Fields(system, n_pars)
    setup = time.perf_counter() - start
    plan = [
        (seg, system.parameters(scenario, seg.speed_rate, seg.course_rate))
        for seg in scenario.base.segments(settings.duration)
    ]
    y0 = np.asarray(system.initial_state(scenario))
    legs = _Legs(ta, fields, grid, progress, settings.duration)
    end = legs.run(y0, plan)
    n_slow = len(averaged_states(system))
    data = np.concatenate(legs.chunks) if legs.chunks else np.empty((0, n_slow + 2))
    t = np.asarray(grid[: len(data)], dtype=np.float64)
    t_reached = float(ta.time) if math.isfinite(ta.time) else (float(t[-1]) if len(t) else 0.0)
    return trajectory(
        t,
        _trajectory_columns(data, n_slow, scenario.earth.radius, system.liquid),
        None,
        scenario=scenario,
        solver="taylor",
        tolerance=settings.tolerance,
        steps=legs.steps,
        wall_time=end.wall_time,
        setup_time=setup,
        status=end.status,
        message=stopped_message(end.status, end.message, t_reached, settings.duration),
        t_reached=t_reached,
        model="averaged",
        model_reason=choice.reason,
    )


class _Legs:
    """The averaged model's integration, leg by leg of the voyage; the samples and the
    step count so far are kept when it stops."""

    def __init__(
        self,
        ta: Any,
        fields: Fields,
        grid: NDArray[np.float64],
        progress: Progress | None,
        t_end: float,
    ) -> None:
        self.ta, self.fields, self.grid = ta, fields, grid
        self.progress, self.t_end = progress, t_end
        self.chunks: list[NDArray[np.float64]] = []
        self.steps = 0

    def run(self, y0: NDArray[np.float64], plan: list[tuple[Segment, list[float]]]) -> RunEnd:
        """Integrate from the guiding centre of the full state ``y0``; a
        ``KeyboardInterrupt`` or a failure of the integrator ends the run."""
        status: Status = "completed"
        message = "completed"
        start = time.perf_counter()
        try:
            self._legs(y0, plan)
        except KeyboardInterrupt:
            status, message = "interrupted", interrupted_message(None)
        except _AveragedError as exc:
            status, message = "failed", str(exc)
        return RunEnd(status, message, time.perf_counter() - start)

    def _legs(self, y0: NDArray[np.float64], plan: list[tuple[Segment, list[float]]]) -> None:
        ta, fields, grid = self.ta, self.fields, self.grid
        block = block_steps(ta)
        ta.time = 0.0
        ta.state[:] = centre_of(fields, y0, plan[0][1], 0.0)
        previous = plan[0][1]
        for k, (seg, pars) in enumerate(plan):
            if k:  # the base acceleration jumps: so does the guiding centre
                x = np.array(ta.state)
                u_before, _ = fields(x, previous, seg.start)
                u_after, b = fields(x, pars, seg.start)
                ta.state[0:2] = x[:2] + np.linalg.solve(b, u_after - u_before)
            ta.pars[:] = pars
            previous = pars
            last = k == len(plan) - 1
            pts = grid[(grid >= seg.start) & ((grid <= seg.end) if last else (grid < seg.end))]
            if len(pts):
                if pts[0] > ta.time:
                    self._count(propagate_until(ta, float(pts[0]), block))
                res = propagate_grid(ta, pts, block)
                self._count(res)
                out = res.rows
                self.chunks.append(np.column_stack([out, fields.rates(out, pars, pts)]))
            self._count(propagate_until(ta, seg.end, block))
            if self.progress is not None:
                self.progress(float(ta.time), self.t_end)

    def _count(self, res: Propagation) -> None:
        """Count a propagation's steps; fail unless it reached its time."""
        self.steps += res.steps
        _check(res.outcome, self.ta)


def _trajectory_columns(
    data: NDArray[np.float64], n_slow: int, radius: float, liquid: bool
) -> NDArray[np.float64]:
    """The output columns (those of :func:`~gyrocompass.solvers.simulate`) of the
    averaged states ``data`` followed by the slow rates :math:`u`."""
    columns = [data[:, 0], data[:, 1], data[:, n_slow], data[:, n_slow + 1]]
    columns += [data[:, 2], data[:, 3] * radius, data[:, 4]]
    if liquid:
        columns.append(data[:, 5])
    return np.column_stack(columns)


def _check(outcome: Any, ta: Any) -> None:
    import heyoka as hy

    if outcome != hy.taylor_outcome.time_limit:
        raise _AveragedError(f"heyoka stopped with outcome {outcome} at t = {ta.time:.9g} s")


class _AveragedError(RuntimeError):
    pass

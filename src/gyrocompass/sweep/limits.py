"""Bounds of a sweep, checked before any work: its size, and the run of each point.

A sweep point is refused what a single ``gyrocompass simulate`` run is refused: more
output samples than :data:`MAX_SAMPLES`, an integration estimated (from the scenario
alone, :func:`~gyrocompass.solvers.estimate.estimate_run` without calibration, so the
same on every machine) to take longer than :data:`MAX_RUN_TIME`, or an integrator whose
compilation would take longer than :data:`MAX_COMPILE`: a run setting out of reach
(duration, output step, harmonics) refuses the sweep when its file is read, a physical
value (a rate) the points that have it, each with its error in its row.  The sweep as
a whole may have at most :data:`MAX_POINTS` points (its inputs alone fill memory
beyond that), :data:`MAX_AXIS_VALUES` values along one grid axis and :data:`MAX_CHUNKS`
chunks (the part files are numbered with six digits).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from gyrocompass.io import ScenarioError
from gyrocompass.model import InputError, Scenario
from gyrocompass.model.scenario import MAX_COMPILE as MAX_COMPILE
from gyrocompass.model.scenario import MAX_RUN_TIME as MAX_RUN_TIME
from gyrocompass.model.scenario import MAX_SAMPLES as MAX_SAMPLES
from gyrocompass.model.scenario import SLOW_PER_SECOND

#: Most points of one sweep.
MAX_POINTS = 10_000_000
#: Most values of one grid axis: each is kept as the file's text and in SI, and checked
#: by the scenario loader before any work (a quarter of a millisecond each).
MAX_AXIS_VALUES = 1_000_000
#: Most chunks of one sweep: ``part-000000.parquet`` to ``part-999999.parquet``.
MAX_CHUNKS = 1_000_000
# A point's run: the limits of a single ``gyrocompass simulate`` run by default.


@dataclass(frozen=True)
class RunLimits:
    """What one point's run may cost.

    Attributes
    ----------
    max_samples
        Output samples.
    max_run_time
        Estimated seconds of integration (the analytic estimate, machine-independent).
    max_compile
        Estimated seconds of compilation of the Taylor integrator.
    """

    max_samples: int = MAX_SAMPLES
    max_run_time: float = MAX_RUN_TIME
    max_compile: float = MAX_COMPILE


def check_size(shape: tuple[int, ...], samples: int, chunk: int) -> None:
    """Refuse a sweep of more than :data:`MAX_POINTS` points or :data:`MAX_CHUNKS`
    chunks: ``shape`` grid values along each axis, ``samples`` draws at each grid
    point, ``chunk`` points a chunk.

    Raises
    ------
    ScenarioError
        Naming ``grid``, ``samples`` (the draws alone are too many) or ``chunk``.
    """
    n_points = math.prod(shape) * samples
    if n_points > MAX_POINTS:
        sizes = " x ".join(str(n) for n in shape) or "1"
        raise ScenarioError(
            f"the sweep has {n_points:,} points ({sizes} grid values x {samples:,} samples), "
            f"more than the {MAX_POINTS:,} a sweep may have; use fewer values or samples",
            key="samples" if samples > MAX_POINTS else "grid",
        )
    n_chunks = -(-n_points // chunk)
    if n_chunks > MAX_CHUNKS:
        raise ScenarioError(
            f"the sweep's {n_points:,} points make {n_chunks:,} chunks of {chunk}, more than "
            f"the {MAX_CHUNKS:,} a sweep may have; raise chunk",
            key="chunk",
        )


def is_run_setting(key: str | None) -> bool:
    """Whether a :func:`check_run` refusal blames a setting of the run (its duration,
    output step, the harmonics to compile) rather than a physical value of the point
    (a motion too fast to follow): a sweep file's setting refuses the sweep before any
    work, a physical value only the points that have it."""
    return key is not None and (key.startswith("simulation.") or key == "base.harmonics")


def check_run(
    scenario: Scenario,
    limits: RunLimits = RunLimits(),
    *,
    output_step: float | None = None,
    model: str = "exact",
) -> None:
    """Refuse, before it starts, a run of ``scenario`` (its own ``[simulation]``
    settings, or ``output_step``) beyond ``limits``, as ``gyrocompass simulate`` refuses
    one; the integration's time is estimated for the exact model only (the averaged
    model does not follow the nutation).

    Raises
    ------
    ScenarioError
        Naming the scenario key at fault (``simulation.output_step``,
        ``simulation.duration`` or the key that sets the fastest motion).
    """
    from gyrocompass.solvers import choose_model
    from gyrocompass.solvers.estimate import STEP_SECONDS, estimate_run

    sim = scenario.simulation
    try:
        scenario.base.check_track(sim.duration, scenario.earth.radius)
    except InputError as exc:
        raise ScenarioError(
            str(exc).removeprefix("base.follow_latitude: "), key="base.follow_latitude"
        ) from None
    step = sim.step() if output_step is None else output_step
    est = estimate_run(scenario, output_step=output_step, calibrate=False)
    if est.n_samples > limits.max_samples:
        key = "simulation.duration" if output_step is not None else "simulation.output_step"
        raise ScenarioError(
            f"{step:g} s over {sim.duration:g} s gives {est.n_samples:,} samples, more than "
            f"the {limits.max_samples:,} a run may have",
            key=key,
        )
    if model != "exact":
        run_settings = replace(sim, output_step=step)
        if choose_model(replace(scenario, simulation=run_settings), model).model != "exact":
            return
    if est.compile_seconds > limits.max_compile:
        raise ScenarioError(
            f"{len(scenario.base.harmonics)} harmonics would take about "
            f"{est.compile_seconds:.3g} s to compile for the taylor solver, more than the "
            f"{limits.max_compile:g} s a run may take",
            key="base.harmonics",
        )
    # At the reference time per step: the same verdict on every machine.
    seconds = est.reference_seconds - est.compile_seconds
    if not seconds <= limits.max_run_time:
        fast = est.fastest
        slow_motion = seconds / sim.duration >= SLOW_PER_SECOND or not math.isfinite(seconds)
        key = fast.key if slow_motion else "simulation.duration"
        raise ScenarioError(
            f"the run is estimated at {est.steps:.3g} integrator steps ({fast.what} at "
            f"{fast.rate:.3g} rad/s over {sim.duration:g} s), about {seconds:.3g} s at the "
            f"reference {STEP_SECONDS[est.solver] * 1e6:g} µs a step, more "
            f"than the {limits.max_run_time:g} s a run may take",
            key=key,
        )

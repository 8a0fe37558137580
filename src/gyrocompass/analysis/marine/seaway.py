"""The gyrocompass in a seaway: the heading error of a run on a sea state (or a motion
log), its rectified mean, spread and worst 10-minute mean over a Monte Carlo of seeds,
beside the sine-wave rolling error of the same variance.

**The heading error** is :math:`\\alpha - \\alpha^*`, the azimuth less the settle point
of the same instrument on a quiet sea (its speed and latitude errors, which the
compass's correctors remove); a run starts there, settled, so that what it shows is what
the sea adds.  Its mean over the run is the rectified error (the intercardinal rolling
error of a seaway), its standard deviation the swing the sea drives, its worst
10-minute mean (the largest :math:`|\\cdot|` of the running mean over 600 s) what a
helmsman steering by it over ten minutes would see.

**The sine-wave equivalent** (:func:`equivalent_rolling_motion`): roll and pitch of the
same variances (amplitude :math:`\\sqrt2\\,\\sigma`), at the roll's mean encounter
period :math:`T_1 = 2\\pi m_0/m_1`, with the phase of the roll-pitch cross-spectrum
(:math:`\\arg\\sum_i c_{p,i}\\bar c_{r,i}`), the compass at the lever arm's height; its
rolling error is :func:`~gyrocompass.analysis.marine.rolling.rolling_error` (the
periodic motion by harmonic balance).

**The model** of each run is :func:`~gyrocompass.solvers.simulate`'s ``"auto"`` by
default: the nutation-averaged model where its rule holds (the sea's encounter
frequencies are about :math:`10^{-3}` of the nutation's, far inside the rule), the
exact one where it does not (an instrument whose nutation grows, or one whose
gyroscopic matrix has no oscillating nutation); each result says which ran and why.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.marine.rolling import rolling_error
from gyrocompass.analysis.marine.rolling_motion import RollingMotion
from gyrocompass.analysis.marine.settling import Settling, settle_point, settling_time
from gyrocompass.model import ComputationError, InitialState, InputError, Scenario
from gyrocompass.model.sea import SeaComponents, sea_components
from gyrocompass.solvers import Trajectory, simulate

#: The running mean's window, s (the "worst 10-minute mean").
WINDOW = 600.0
#: Sample step of a seaway run, s: a tenth of the shortest wave period a ship feels.
STEP = 0.5


def quiet(scenario: Scenario) -> Scenario:
    """``scenario`` without its sea state and motion log."""
    return replace(scenario, base=replace(scenario.base, sea=None, record=None))


@dataclass(frozen=True, eq=False)
class SeawayRun:
    """One run in a seaway.

    Attributes
    ----------
    t
        Sample times, s.
    roll, pitch
        The deck's roll and pitch at the samples, rad.
    heading_error
        :math:`\\alpha - \\alpha^*` at the samples, rad.
    running_mean
        Its mean over the :data:`WINDOW` s before each sample (NaN in the first window).
    settle_point
        :math:`\\alpha^*` of the quiet sea, rad.
    run_in
        The first seconds left out of the statistics (the swing from the quiet sea's
        settle point to the seaway's), s.
    mean, std, worst_window_mean
        The heading error's mean, standard deviation and largest-magnitude running mean
        (with its sign) after ``run_in``, rad.
    trajectory
        The run (its ``model``, ``model_reason`` and ``wall_time``).
    """

    t: NDArray[np.float64]
    roll: NDArray[np.float64]
    pitch: NDArray[np.float64]
    heading_error: NDArray[np.float64]
    running_mean: NDArray[np.float64]
    settle_point: float
    run_in: float
    mean: float
    std: float
    worst_window_mean: float
    trajectory: Trajectory

    def to_dict(self) -> dict[str, Any]:
        return {
            "duration_s": float(self.t[-1]) if len(self.t) else 0.0,
            "run_in_s": self.run_in,
            "settle_point_deg": math.degrees(self.settle_point),
            "mean_error_deg": math.degrees(self.mean),
            "std_error_deg": math.degrees(self.std),
            "worst_10min_mean_deg": math.degrees(self.worst_window_mean),
            "model": self.trajectory.model,
            "model_reason": self.trajectory.model_reason,
            "wall_time_s": self.trajectory.wall_time,
        }


def _deck_angle(scenario: Scenario, axis: str, t: NDArray[np.float64]) -> NDArray[np.float64]:
    out = np.zeros_like(t)
    for o in scenario.base.oscillations:
        if o.axis == axis:
            out += o.amplitude * np.sin(o.angular_frequency * t + o.phase)
    return out


def running_mean(t: NDArray[np.float64], x: NDArray[np.float64], window: float) -> NDArray:
    """The mean of ``x`` over the ``window`` s before each uniform sample (NaN before a
    whole window)."""
    if len(t) < 2:
        return np.full_like(x, np.nan)
    n = round(window / float(t[1] - t[0]))
    out = np.full_like(x, np.nan)
    if 1 <= n <= len(x):
        c = np.concatenate(([0.0], np.cumsum(x)))
        out[n - 1 :] = (c[n:] - c[:-n]) / n
    return out


def seaway_run(
    scenario: Scenario,
    *,
    duration: float | None = None,
    model: str = "auto",
    step: float = STEP,
    settled: bool = True,
    run_in: float = 0.0,
) -> SeawayRun:
    """Run ``scenario`` (its sea state or motion log in its base) and read the heading
    error (module notes).

    Parameters
    ----------
    scenario
        The instrument and the ship in its sea.
    duration
        s (default: the scenario's); at least one :data:`WINDOW`.
    model
        ``"auto"``, ``"exact"`` or ``"averaged"`` (:func:`~gyrocompass.simulate`).
    step
        Sample step, s.
    settled
        Start at the quiet sea's settle point (else at the scenario's initial state).
    run_in
        s left out of the statistics: the compass swings from the quiet sea's settle
        point to the seaway's over its damping time (:math:`1/\\sigma` of the slow mode,
        :func:`~gyrocompass.analysis.marine.settling.settle_point`), and a mean taken
        before that holds the swing.

    Raises
    ------
    InputError
        A duration shorter than the run-in and one window, or no settle point (a
        laboratory base).
    ComputationError
        A run that did not complete.
    """
    duration = scenario.simulation.duration if duration is None else duration
    if not (run_in >= 0.0 and duration >= run_in + WINDOW):
        raise InputError(
            f"a seaway run must last at least its run-in ({run_in:g} s) and the "
            f"{WINDOW / 60:g}-minute window; got {duration:g} s"
        )
    sp = settle_point(quiet(scenario))
    if settled:
        scenario = replace(scenario, initial=InitialState(alpha=sp.alpha, beta=sp.beta))
    n = math.floor(duration / step + 1e-9) + 1
    times = step * np.arange(n)
    run = simulate(scenario, duration=duration, times=times, model=model)
    if not run.completed:
        raise ComputationError(f"the seaway run did not complete: {run.message}")
    t = np.asarray(run.t, dtype=float)
    err = np.asarray(run.alpha, dtype=float) - sp.alpha
    rm = running_mean(t, err, WINDOW)
    after = t >= run_in - 1e-9
    # Windows wholly after the run-in.
    windows = rm[np.isfinite(rm) & (t >= run_in + WINDOW - 1e-9)]
    worst = float(windows[np.argmax(np.abs(windows))]) if len(windows) else math.nan
    return SeawayRun(
        t=t,
        roll=_deck_angle(scenario, "roll", t),
        pitch=_deck_angle(scenario, "pitch", t),
        heading_error=err,
        running_mean=rm,
        settle_point=sp.alpha,
        run_in=run_in,
        mean=float(np.mean(err[after])),
        std=float(np.std(err[after])),
        worst_window_mean=worst,
        trajectory=run,
    )


def equivalent_rolling_motion(scenario: Scenario) -> RollingMotion:
    """The sine-wave roll and pitch of the same variances as the scenario's sea (module
    notes).

    Raises
    ------
    InputError
        A scenario without a sea state, or a sea that neither rolls nor pitches the ship.
    """
    sea = scenario.base.sea
    if sea is None:
        raise InputError("the sine-wave equivalent needs a sea state (base.sea); got none")
    comp: SeaComponents = sea_components(sea, scenario.base.speed)
    zero = np.zeros(len(comp.encounter), dtype=complex)
    roll = comp.response.get("roll", zero)
    pitch = comp.response.get("pitch", zero)
    # Phases in the frame of |w_e| (a following sea's negative w_e runs backwards).
    neg = comp.encounter < 0.0
    roll = np.where(neg, np.conj(roll), roll)
    pitch = np.where(neg, np.conj(pitch), pitch)
    we = np.abs(comp.encounter)
    main = roll if np.any(roll != 0.0) else pitch
    p = np.abs(main) ** 2
    if not np.any(p > 0.0):
        raise InputError("base.sea: the sea neither rolls nor pitches the ship")
    period = 2.0 * math.pi * float(np.sum(p)) / float(np.sum(p * we))
    cross = complex(np.sum(pitch * np.conj(roll)))
    phase = math.atan2(cross.imag, cross.real) if cross != 0.0 else 0.0
    sigma_r = math.sqrt(0.5 * float(np.sum(np.abs(roll) ** 2)))
    sigma_p = math.sqrt(0.5 * float(np.sum(np.abs(pitch) ** 2)))
    return RollingMotion(
        period,
        math.sqrt(2.0) * sigma_r,
        math.sqrt(2.0) * sigma_p,
        phase,
        scenario.base.lever_arm[2],
    )


@dataclass(frozen=True)
class SeawayCell:
    """The heading error on one course over a Monte Carlo of seeds.

    Attributes
    ----------
    course
        rad.
    seeds
        The seeds run.
    mean, std, worst_window_mean
        Per seed, rad (as :class:`SeawayRun`).
    sine_error
        The sine-wave rolling error of the same variance on this course, rad (NaN when
        the harmonic balance found no periodic motion).
    models
        The model each run used.
    """

    course: float
    seeds: tuple[int, ...]
    mean: tuple[float, ...]
    std: tuple[float, ...]
    worst_window_mean: tuple[float, ...]
    sine_error: float
    models: tuple[str, ...]

    @property
    def mean_error(self) -> float:
        """The seeds' mean of the rectified error, rad."""
        return float(np.mean(self.mean))

    @property
    def seed_spread(self) -> float:
        """The standard deviation of the rectified error over the seeds, rad."""
        return float(np.std(self.mean, ddof=1)) if len(self.mean) > 1 else 0.0

    @property
    def worst(self) -> float:
        """The worst 10-minute mean over all seeds (largest magnitude, its sign), rad."""
        w = np.asarray(self.worst_window_mean)
        return float(w[np.argmax(np.abs(w))])

    def to_dict(self) -> dict[str, Any]:
        return {
            "course_deg": math.degrees(self.course),
            "seeds": len(self.seeds),
            "mean_error_deg": math.degrees(self.mean_error),
            "mean_error_seed_std_deg": math.degrees(self.seed_spread),
            "std_error_deg": math.degrees(float(np.mean(self.std))),
            "worst_10min_mean_deg": math.degrees(self.worst),
            "sine_equivalent_error_deg": math.degrees(self.sine_error),
            "models": sorted(set(self.models)),
        }


def seaway_errors(
    scenario: Scenario,
    courses: Sequence[float],
    seeds: Sequence[int],
    *,
    duration: float | None = None,
    model: str = "auto",
    run_in: float = 0.0,
) -> tuple[SeawayCell, ...]:
    """The heading error on each of ``courses`` (rad) over the sea's ``seeds``, beside
    the sine-wave rolling error of the same variance (module notes); ``run_in`` as
    :func:`seaway_run`.

    Raises
    ------
    InputError
        No sea state, no course or seed, or as :func:`seaway_run`.
    """
    sea = scenario.base.sea
    if sea is None:
        raise InputError("a seaway Monte Carlo needs a sea state (base.sea); got none")
    if not courses or not seeds:
        raise InputError("a seaway Monte Carlo needs at least one course and one seed")
    cells = []
    motion = equivalent_rolling_motion(scenario)
    for course in courses:
        means, stds, worsts, models = [], [], [], []
        for seed in seeds:
            base = replace(scenario.base, course=course, sea=replace(sea, seed=seed))
            run = seaway_run(
                replace(scenario, base=base), duration=duration, model=model, run_in=run_in
            )
            means.append(run.mean)
            stds.append(run.std)
            worsts.append(run.worst_window_mean)
            models.append(run.trajectory.model)
        try:
            sine = rolling_error(quiet(scenario), motion, course).error
        except ComputationError:
            sine = math.nan
        cells.append(
            SeawayCell(
                course,
                tuple(seeds),
                tuple(means),
                tuple(stds),
                tuple(worsts),
                sine,
                tuple(models),
            )
        )
    return tuple(cells)


@dataclass(frozen=True, eq=False)
class SeawaySettling:
    """When a compass switched on in a seaway settles (ISO 22090-1's definition applied
    to :math:`\\alpha - \\alpha^*`, :func:`~gyrocompass.analysis.marine.settling.settling_time`),
    beside the same start on a quiet sea."""

    seaway: Settling
    quiet: Settling
    models: tuple[str, str]


def seaway_settling(
    scenario: Scenario, *, duration: float | None = None, model: str = "auto"
) -> SeawaySettling:
    """The settling time from the scenario's initial state in its seaway and on a quiet
    sea, with readings every minute."""
    from gyrocompass.analysis.marine.settling import READING_STEP

    duration = scenario.simulation.duration if duration is None else duration
    sp = settle_point(quiet(scenario))
    n = math.floor(duration / READING_STEP + 1e-9) + 1
    times = READING_STEP * np.arange(n)
    out = []
    models = []
    for sc in (scenario, quiet(scenario)):
        run = simulate(sc, duration=duration, times=times, model=model)
        models.append(run.model)
        if len(run.t) < 2:
            raise ComputationError(f"the settling run did not complete: {run.message}")
        out.append(settling_time(run.t, np.asarray(run.alpha) - sp.alpha))
    return SeawaySettling(out[0], out[1], (models[0], models[1]))

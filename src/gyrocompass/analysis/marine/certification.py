"""The marine performance standards for gyrocompasses, run as scenarios on an instrument.

Each clause of a standard becomes a simulation (or an equilibrium computation) of the
full nonlinear equations with the instrument of a scenario; its measured value is set
against the clause's limit.  The limits and where they come from are in
:data:`STANDARDS`; a clause whose exact text could not be confirmed says so in
``source_note``, and the report repeats it.

The heading error read off the instrument is :math:`\\alpha` less the corrections a
navigator (or the compass's correctors) applies: the classical speed error
:math:`\\delta` for the ship's speed, course and latitude and, for damping in tilt, the
classical latitude error.  The positive sense is west of north, as :math:`\\alpha`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, fields, replace
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.marine.rolling import rolling_error_table
from gyrocompass.analysis.marine.schuler import manoeuvre_start, undamped_period
from gyrocompass.analysis.marine.settling import (
    READING_STEP,
    classical_latitude_error,
    heading_corrections,
    settling_time,
)
from gyrocompass.analysis.steady.equilibrium import classical_speed_error, equilibrium
from gyrocompass.analysis.steady.modes import modes
from gyrocompass.model import (
    ComputationError,
    InitialState,
    InputError,
    Leg,
    Oscillation,
    Scenario,
)
from gyrocompass.model.base import MAX_LATITUDE
from gyrocompass.model.scenario import MAX_TILT
from gyrocompass.solvers import Trajectory, simulate
from gyrocompass.solvers.averaged import MAX_NUTATION_GROWTH, MODELS

KNOT = 1852.0 / 3600.0
HOUR = 3600.0
# Settle-point readings (A.424(XI) 2.4 / ISO 22090-1 3.11): ten at 20-min intervals.
READINGS, READING_INTERVAL = 10, 1200.0
# Settling while rolling and pitching (A.821(19) 4.2.1, ISO 22090-1 5.3.1): simple
# harmonic roll and pitch of any period 6-15 s, 5 deg amplitude, 0.22 m/s^2 maximum
# horizontal acceleration.  The whole range is scanned by the periodic motion of the
# rolling compass (gyrocompass.analysis.marine.rolling) in ROLL_SCAN_STEP steps, and the run-up is
# simulated at the two ends and at the worst period of the scan.
ROLL_PERIODS = (6.0, 15.0)
ROLL_SCAN_STEP = 0.25
ROLL_AMPLITUDE = math.radians(5.0)
ROLL_ACCELERATION = 0.22
# The heading of the rolling run-up: intercardinal, where roll and pitch rectify.
ROLL_HEADING = math.radians(45.0)

StandardKey = Literal["a424", "a821", "iso22090"]
Progress = Callable[[float, float], None]


@dataclass(frozen=True)
class Limit:
    """One clause's limit and where it comes from.

    Attributes
    ----------
    value
        The limit, deg (or s for a settling time), before the secant factor.
    secant
        True when the limit is ``value`` times :math:`\\sec\\varphi`.
    clause
        The clause's number in the standard.
    confirmed
        True if the clause's text was read in a copy of the standard; False if the value
        is the one commonly cited but its text could not be confirmed.
    note
        Where it was read, or what is assumed.
    """

    value: float
    secant: bool
    clause: str
    confirmed: bool
    note: str

    def at(self, latitude: float) -> float:
        return self.value / math.cos(latitude) if self.secant else self.value

    @property
    def unit(self) -> str:
        """The unit the clause reports in: ``"h"`` for a time limit, else ``"deg"``."""
        return "h" if not self.secant and self.value >= HOUR else "deg"


@dataclass(frozen=True)
class Standard:
    """A performance standard: its test conditions and the limits of its clauses."""

    key: StandardKey
    title: str
    max_latitude: float
    speed: float
    turn_rate: float
    acceleration: float
    conditions_note: str
    settling: Limit
    settle_point: Limit
    settle_rms: Limit
    repeatability: Limit
    speed_change: Limit
    course_change: Limit
    residual: Limit
    rolling: Limit

    def limits(self) -> dict[str, Limit]:
        """Every clause's limit by the clause's key (:attr:`ClauseResult.key`)."""
        return {f.name: v for f in fields(self) if isinstance(v := getattr(self, f.name), Limit)}


_NSI = "read in the Netherlands Shipping Inspectorate's copy of A.821(19)"
_ISO = "read in a published draft of ISO 22090-1"
_A424_DEF = "definitions 2.3-2.5 read in Transport Canada's TP 3668 copy of A.424(XI)"
_UNCONFIRMED = "commonly cited value; the clause's text could not be confirmed"

STANDARDS: dict[str, Standard] = {
    "a821": Standard(
        key="a821",
        title="IMO A.821(19), gyrocompasses for high-speed craft",
        max_latitude=math.radians(70.0),
        speed=70.0 * KNOT,
        turn_rate=math.radians(20.0),
        acceleration=2.0,
        conditions_note=(
            "70 kn, turns at 20 deg/s (4.2.3); the rate of the speed change is not stated "
            "by A.821(19): 2 m/s^2 is taken, ISO 22090-1's maximum"
        ),
        settling=Limit(6 * HOUR, False, "4.1.1", True, _NSI),
        settle_point=Limit(0.75, True, "4.1.2", True, _NSI),
        settle_rms=Limit(0.25, True, "4.1.2", True, _NSI),
        repeatability=Limit(0.25, True, "4.1.3", True, _NSI),
        speed_change=Limit(2.0, False, "4.2.3", True, _NSI),
        course_change=Limit(3.0, False, "4.2.3", True, _NSI),
        residual=Limit(0.25, True, "4.2.3", True, _NSI),
        rolling=Limit(6 * HOUR, False, "4.2.1", True, _NSI),
    ),
    "a424": Standard(
        key="a424",
        title="IMO A.424(XI), gyrocompasses",
        max_latitude=math.radians(60.0),
        speed=20.0 * KNOT,
        turn_rate=math.radians(3.0),
        acceleration=2.0,
        conditions_note=(
            "20 kn; A.424(XI) states no rate of turn or of speed change: 3 deg/s and "
            "2 m/s^2 are taken (assumptions, not from the standard)"
        ),
        settling=Limit(
            6 * HOUR,
            False,
            "3.1",
            False,
            "6 h at latitudes up to 60 deg, read in secondary summaries only; " + _A424_DEF,
        ),
        settle_point=Limit(
            0.75,
            True,
            "3.2",
            False,
            "0.75 deg sec(lat) read in a survey citing A.424(XI) (class A), not in its text",
        ),
        settle_rms=Limit(0.25, True, "3.2", False, _UNCONFIRMED),
        repeatability=Limit(0.25, True, "3.3", False, _UNCONFIRMED),
        speed_change=Limit(2.0, False, "3.5", False, _UNCONFIRMED),
        course_change=Limit(3.0, False, "3.5", False, _UNCONFIRMED),
        residual=Limit(0.25, True, "3.5", False, _UNCONFIRMED),
        rolling=Limit(6 * HOUR, False, "3.4", False, _UNCONFIRMED),
    ),
    "iso22090": Standard(
        key="iso22090",
        title="ISO 22090-1, transmitting heading devices: gyrocompasses",
        max_latitude=math.radians(70.0),
        speed=20.0 * KNOT,
        turn_rate=math.radians(20.0),
        acceleration=2.0,
        conditions_note="20 kn, turns at 20 deg/s, horizontal acceleration 2 m/s^2 (5.3.3)",
        settling=Limit(
            6 * HOUR, False, "5.2.1", False, "5.2 (static) not confirmed; A.424(XI)'s 6 h taken"
        ),
        settle_point=Limit(
            0.75, True, "5.2.2", False, "5.2 not confirmed; A.424(XI)'s 0.75 deg sec(lat) taken"
        ),
        settle_rms=Limit(0.25, True, "5.2.2", False, "5.2 not confirmed; A.424(XI)'s value"),
        repeatability=Limit(0.25, True, "5.2.3", False, "5.2 not confirmed; A.424(XI)'s value"),
        speed_change=Limit(3.0, False, "5.3.3", True, _ISO),
        course_change=Limit(4.5, False, "5.3.3", True, _ISO),
        residual=Limit(0.35, True, "5.3.3", True, _ISO),
        rolling=Limit(6 * HOUR, False, "5.3.1", True, _ISO),
    ),
}


def standard(key: str) -> Standard:
    """The standard named ``key`` (a424, a821, iso22090)."""
    if key not in STANDARDS:
        raise InputError(f"--standard must be one of {', '.join(sorted(STANDARDS))}; got {key!r}")
    return STANDARDS[key]


Verdict = Literal["pass", "fail", "not evaluated"]


@dataclass(frozen=True, eq=False)
class ClauseResult:
    """One clause run on the instrument.

    Attributes
    ----------
    key, title
        Identifier and a short description.
    source
        The standard and clause, e.g. ``"IMO A.821(19) 4.1.2"``; ``confirmed`` and
        ``source_note`` say whether its text was read.
    conditions
        How it was simulated.
    limit, measured, margin, unit
        The limit, the measured value and ``limit - measured``, in ``unit`` (deg or h).
    verdict
        ``"pass"``, ``"fail"`` or ``"not evaluated"`` (with ``note`` saying why).
    t, error
        The heading-error record the clause was judged on (s, deg), for its plot.
    band
        The limit drawn on the plot, deg (None for a time limit).
    marker
        A time to mark on the plot (the settling time), s, or None.
    wall_time
        Seconds spent on the clause.
    model
        The model its simulations used: ``"exact"``, ``"averaged"``, ``"exact and
        averaged"`` (its runs differed), or ``"equilibrium"`` (no simulation: the exact
        settle point); ``"none"`` for a clause not run.
    details
        Further figures of the clause for scripts (the rolling clause's scan of periods),
        or None.
    """

    key: str
    title: str
    source: str
    confirmed: bool
    source_note: str
    conditions: str
    limit: float
    measured: float
    margin: float
    unit: str
    verdict: Verdict
    note: str
    t: NDArray[np.float64]
    error: NDArray[np.float64]
    band: float | None
    marker: float | None
    wall_time: float
    model: str = "none"
    details: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        out = {
            "key": self.key,
            "title": self.title,
            "source": self.source,
            "source_confirmed": self.confirmed,
            "source_note": self.source_note,
            "conditions": self.conditions,
            "limit": self.limit,
            "measured": self.measured if math.isfinite(self.measured) else None,
            "margin": self.margin if math.isfinite(self.margin) else None,
            "unit": self.unit,
            "verdict": self.verdict,
            "note": self.note,
            "wall_time_s": self.wall_time,
            "model": self.model,
        }
        if self.details is not None:
            out["details"] = self.details
        return out


@dataclass(frozen=True)
class StabilityCheck:
    """The instrument's linear stability at rest at one latitude of the suite.

    Attributes
    ----------
    latitude
        rad: the run-ups' (the standard's top latitude) or the manoeuvres'.
    nutation_growth, slow_growth
        The largest real parts of the nutation pair and of the slow pair of
        :func:`~gyrocompass.analysis.steady.modes.modes`, 1/s; positive grows.
    stable
        False if either grows by more than
        :data:`~gyrocompass.solvers.averaged.MAX_NUTATION_GROWTH` (0.1 %) over an hour
        (:data:`STABILITY_HORIZON`), the stretch the run-ups are integrated in; a rate
        at the rounding level of the eigen-solver (an undamped instrument's) is far
        below that.
    """

    latitude: float
    nutation_growth: float
    slow_growth: float
    stable: bool

    def line(self) -> str:
        """One line for the report."""
        lat = f"latitude {math.degrees(self.latitude):g} deg"
        rates = (
            f"nutation growth {self.nutation_growth:.3g} 1/s, slow mode {self.slow_growth:.3g} 1/s"
        )
        if self.stable:
            return f"stable at {lat}: {rates}"
        pairs = (("nutation", self.nutation_growth), ("slow mode", self.slow_growth))
        grows = " and the ".join(name for name, rate in pairs if _grows(rate))
        return f"UNSTABLE at {lat}: the {grows} grows ({rates}); the clauses use the exact model"

    def to_dict(self) -> dict[str, Any]:
        return {
            "latitude_deg": math.degrees(self.latitude),
            "nutation_growth_1_s": self.nutation_growth,
            "slow_growth_1_s": self.slow_growth,
            "stable": self.stable,
        }


#: The longest stretch of the suite in one model choice: a run-up is integrated an hour
#: at a time (the nutation's growth over it decides the model of each hour).
STABILITY_HORIZON = HOUR


def stability(scenario: Scenario, std: Standard, options: Options) -> tuple[StabilityCheck, ...]:
    """The instrument's linear stability at rest at the suite's latitudes (the run-ups',
    then the manoeuvres' if it differs), from :func:`~gyrocompass.analysis.steady.modes.modes`.

    A nutation that grows over an hour by more than
    :data:`~gyrocompass.solvers.averaged.MAX_NUTATION_GROWTH` (damping in tilt without a
    nutation damper: a circulatory torque, Kelvin-Tait-Chetaev) or a slow mode that grows
    makes the check fail; ``auto`` then integrates the clauses with the exact model.
    """
    out = []
    for phi in dict.fromkeys(
        (_run_up_latitude(scenario, std), _manoeuvre_latitude(scenario, std, options))
    ):
        mo = modes(_at_rest(scenario, phi))
        stable = not (_grows(mo.nutation_growth) or _grows(mo.slow_growth))
        out.append(StabilityCheck(phi, mo.nutation_growth, mo.slow_growth, stable))
    return tuple(out)


def _grows(rate: float) -> bool:
    return rate * STABILITY_HORIZON > MAX_NUTATION_GROWTH


def _run_up_latitude(scenario: Scenario, std: Standard) -> float:
    """The run-ups' latitude: the standard's top latitude, on the scenario's side."""
    return math.copysign(std.max_latitude, scenario.base.latitude or 1.0)


def _manoeuvre_latitude(scenario: Scenario, std: Standard, options: Options) -> float:
    """The manoeuvres' latitude: the option's or the scenario's, capped at the top."""
    phi = options.latitude if options.latitude is not None else scenario.base.latitude
    return math.copysign(min(abs(phi), std.max_latitude), phi)


@dataclass(frozen=True, eq=False)
class Certification:
    """Every clause of a standard run on one instrument."""

    scenario: Scenario
    standard: Standard
    clauses: tuple[ClauseResult, ...]
    wall_time: float
    stopped: str = ""
    stability: tuple[StabilityCheck, ...] = ()

    @property
    def unstable(self) -> tuple[StabilityCheck, ...]:
        """The latitudes at which the instrument's nutation or slow mode grows."""
        return tuple(c for c in self.stability if not c.stable)

    @property
    def passed(self) -> bool:
        """True if the suite ran to the end and no clause failed (clauses not evaluated
        are listed, not failed)."""
        return not self.stopped and all(c.verdict != "fail" for c in self.clauses)

    def to_dict(self) -> dict[str, Any]:
        return {
            "scenario": self.scenario.name,
            "standard": self.standard.key,
            "standard_title": self.standard.title,
            "passed": self.passed,
            "wall_time_s": self.wall_time,
            "stopped": self.stopped or None,
            "stable": not self.unstable,
            "stability": [c.to_dict() for c in self.stability],
            "clauses": [c.to_dict() for c in self.clauses],
        }


@dataclass(frozen=True)
class Options:
    """Choices of the test that the standards leave open.

    Attributes
    ----------
    run_up_error
        Heading error at switch-on, rad (the repeatability run starts from minus it).
    latitude
        Latitude of the manoeuvre and residual-error clauses, rad; None: the scenario's,
        capped at the standard's top latitude.  The run-ups are at the top latitude.
    model
        ``"auto"`` (the averaged model where its validity rule holds, see
        :func:`gyrocompass.solvers.averaged.choose_model`), ``"exact"`` or
        ``"averaged"``, for every simulation of the suite.
    """

    run_up_error: float = math.radians(5.0)
    latitude: float | None = None
    model: str = "auto"

    def __post_init__(self) -> None:
        if not 0.0 < abs(self.run_up_error) < MAX_TILT:
            raise InputError(
                "--run-up-error must satisfy 0 < |error| < 80 deg; "
                f"got {math.degrees(self.run_up_error):g} deg"
            )
        if self.latitude is not None and not abs(self.latitude) < MAX_LATITUDE:
            raise InputError(
                "--latitude must satisfy |latitude| < 89 deg; got "
                f"{math.degrees(self.latitude):g} deg"
            )
        if self.model not in MODELS:
            raise InputError(f"--model must be one of {', '.join(MODELS)}; got {self.model!r}")


def _heading_error(scenario: Scenario, trajectory: Trajectory) -> NDArray[np.float64]:
    return np.degrees(trajectory.alpha - heading_corrections(scenario, trajectory))


def _result(
    key: str,
    title: str,
    std: Standard,
    limit: Limit,
    latitude: float,
    conditions: str,
    measured: float,
    **extra: Any,
) -> ClauseResult:
    value, unit = limit.at(latitude), limit.unit
    if unit == "h":
        value /= HOUR
    verdict: Verdict = "pass" if measured <= value else "fail"
    return ClauseResult(
        key=key,
        title=title,
        source=f"{std.title.split(',')[0]} {limit.clause}",
        confirmed=limit.confirmed,
        source_note=limit.note,
        conditions=conditions,
        limit=value,
        measured=measured,
        margin=value - measured,
        unit=unit,
        verdict=extra.pop("verdict", verdict),
        note=extra.pop("note", ""),
        t=extra.pop("t", np.empty(0)),
        error=extra.pop("error", np.empty(0)),
        band=extra.pop("band", None),
        marker=extra.pop("marker", None),
        wall_time=extra.pop("wall_time", 0.0),
        model=extra.pop("model", "none"),
        details=extra.pop("details", None),
    )


class SimulationStoppedError(RuntimeError):
    """A clause's simulation was interrupted or failed; ``status`` says which."""

    def __init__(self, status: str, message: str) -> None:
        super().__init__(message)
        self.status = status


def _check(run: Trajectory, what: str) -> None:
    if not run.completed:
        raise SimulationStoppedError(run.status, f"the {what} simulation stopped: {run.message}")


@dataclass(frozen=True)
class _RunUp:
    t: NDArray[np.float64]
    error: NDArray[np.float64]
    settled_at: float
    readings: NDArray[np.float64]
    model: str


def _models(used: set[str]) -> str:
    return " and ".join(sorted(used, key=("exact", "averaged").index))


def _run_up(
    scenario: Scenario, deadline: float, alpha0: float, progress: Progress | None, model: str
) -> _RunUp:
    """Switch on at ``alpha0`` on the scenario's base; integrate an hour at a time until
    the ten settle-point readings after settling are in, or the deadline passes unsettled."""
    current = replace(scenario, initial=InitialState(alpha=alpha0))
    used: set[str] = set()
    ts: list[NDArray[np.float64]] = []
    errs: list[NDArray[np.float64]] = []
    t0 = 0.0
    need = (READINGS - 1) * READING_INTERVAL
    settled_at = math.inf
    while True:

        def chunk_progress(t: float, _end: float, t0: float = t0) -> None:
            if progress is not None:
                progress(t0 + t, deadline + need)

        run = simulate(
            current, duration=HOUR, output_step=READING_STEP, progress=chunk_progress, model=model
        )
        _check(run, "run-up")
        used.add(run.model)
        first = 0 if not ts else 1
        ts.append(t0 + run.t[first:])
        errs.append(_heading_error(current, run)[first:])
        t0 += HOUR
        t, err = np.concatenate(ts), np.concatenate(errs)
        if not math.isfinite(settled_at):
            settled_at = settling_time(t, np.radians(err)).time
        if math.isfinite(settled_at) and t0 >= settled_at + need:
            break
        if not math.isfinite(settled_at) and t0 >= deadline:
            break
        # The base's oscillations go on from where this hour left them.
        base = replace(
            current.base,
            oscillations=tuple(
                replace(o, phase=o.phase + o.angular_frequency * HOUR)
                for o in current.base.oscillations
            ),
        )
        current = replace(current, base=base, initial=InitialState(*run.final_state))
    readings = np.empty(0)
    if math.isfinite(settled_at):
        idx = np.searchsorted(t, settled_at + READING_INTERVAL * np.arange(READINGS) - 1e-6)
        readings = err[idx]
    return _RunUp(t, err, settled_at, readings, _models(used))


def _at_rest(scenario: Scenario, latitude: float) -> Scenario:
    """The scenario's instrument on a level base at rest at ``latitude``: the scenario's
    own voyage, accelerations, harmonics and deck oscillations are left out (each clause
    adds its own)."""
    base = replace(scenario.base, latitude=latitude, speed=0.0, legs=(), harmonics=())
    base = replace(base, acceleration=(0.0, 0.0, 0.0), follow_latitude=False, oscillations=())
    return replace(scenario, base=base)


def _static_clauses(
    scenario: Scenario,
    std: Standard,
    options: Options,
    progress: Callable[[str], Progress],
    out: list[ClauseResult] | None = None,
) -> list[ClauseResult]:
    """The static clauses, appended to ``out`` as each is done (so that an interruption
    keeps those done before it); returns ``out``."""
    out = [] if out is None else out
    phi = _run_up_latitude(scenario, std)
    rest = _at_rest(scenario, phi)
    start = time.perf_counter()
    run = _run_up(
        rest, std.settling.value, options.run_up_error, progress("settling"), options.model
    )
    wall = time.perf_counter() - start
    lat = f"{math.degrees(phi):g} deg"
    cond = (
        f"run-up from a heading error of {math.degrees(options.run_up_error):g} deg on a level "
        f"base at rest at latitude {lat}; settled: three readings 30 min apart within 0.7 deg"
    )
    out.append(
        _result(
            "settling",
            "settling time (static)",
            std,
            std.settling,
            phi,
            cond,
            run.settled_at / HOUR,
            t=run.t,
            error=run.error,
            marker=run.settled_at if math.isfinite(run.settled_at) else None,
            wall_time=wall,
            model=run.model,
        )
    )
    read_cond = f"mean of 10 readings at 20-min intervals after settling, latitude {lat}"
    if len(run.readings) == 0:
        note = "not settled within the run, so no readings"
        for key, title, limit in (
            ("settle_point", "settle point error", std.settle_point),
            ("settle_rms", "RMS of the readings about their mean", std.settle_rms),
            ("repeatability", "repeatability of the settle point", std.repeatability),
        ):
            out.append(
                _result(
                    key,
                    title,
                    std,
                    limit,
                    phi,
                    read_cond,
                    math.inf,
                    verdict="fail",
                    note=note,
                    model=run.model,
                )
            )
        return out
    mean = float(np.mean(run.readings))
    rms = float(np.sqrt(np.mean((run.readings - mean) ** 2)))
    band = std.settle_point.at(phi)
    out.append(
        _result(
            "settle_point",
            "settle point error",
            std,
            std.settle_point,
            phi,
            read_cond,
            abs(mean),
            t=run.t,
            error=run.error,
            band=band,
            marker=run.settled_at,
            model=run.model,
        )
    )
    out.append(
        _result(
            "settle_rms",
            "RMS of the readings about their mean",
            std,
            std.settle_rms,
            phi,
            read_cond,
            rms,
            model=run.model,
        )
    )
    start = time.perf_counter()
    other = _run_up(
        rest, std.settling.value, -options.run_up_error, progress("repeatability"), options.model
    )
    wall = time.perf_counter() - start
    cond = (
        f"second run-up from {-math.degrees(options.run_up_error):g} deg; difference of the "
        "two settle point headings"
    )
    if len(other.readings) == 0:
        out.append(
            _result(
                "repeatability",
                "repeatability of the settle point",
                std,
                std.repeatability,
                phi,
                cond,
                math.inf,
                verdict="fail",
                note="second run-up did not settle",
                t=other.t,
                error=other.error,
                wall_time=wall,
                model=other.model,
            )
        )
        return out
    diff = abs(float(np.mean(other.readings)) - mean)
    out.append(
        _result(
            "repeatability",
            "repeatability of the settle point",
            std,
            std.repeatability,
            phi,
            cond,
            diff,
            t=other.t,
            error=other.error,
            marker=other.settled_at,
            wall_time=wall,
            model=other.model,
        )
    )
    return out


def _manoeuvre(
    scenario: Scenario,
    std: Standard,
    latitude: float,
    leg: Leg,
    start_speed: float,
    start_course: float,
    progress: Progress | None,
    model: str,
) -> tuple[NDArray[np.float64], NDArray[np.float64], str]:
    """Heading error over the manoeuvre and one undamped period after it."""
    base = replace(_at_rest(scenario, latitude).base, speed=start_speed, course=start_course)
    begin = manoeuvre_start(replace(scenario, base=base), leg)
    t1 = begin.base.segments(1e12)[0].end
    period = undamped_period(scenario.instrument, scenario.earth, latitude)
    window = t1 + (period if math.isfinite(period) else 2 * HOUR)
    step = max(1.0, min(READING_STEP, t1 / 20.0))
    run = simulate(begin, duration=window, output_step=step, progress=progress, model=model)
    _check(run, "manoeuvre")
    return run.t, _heading_error(begin, run), run.model


def residual_clause(scenario: Scenario, std: Standard, latitude: float) -> ClauseResult:
    """The residual steady-state error after speed and course correction at the
    standard's speed: the exact settle point less the classical speed and latitude
    corrections, worst over courses 0-315 deg in 45 deg steps."""
    phi = latitude
    lat, kn = f"{math.degrees(phi):g} deg", std.speed / KNOT
    start = time.perf_counter()
    courses = np.radians(np.arange(0.0, 360.0, 45.0))
    residual = []
    for k in courses:
        moving = replace(
            scenario, base=replace(_at_rest(scenario, phi).base, speed=std.speed, course=float(k))
        )
        eq = equilibrium(moving)
        corr = classical_speed_error(eq.rates) + (
            classical_latitude_error(moving) if scenario.instrument.pendulosity > 0 else 0.0
        )
        residual.append(math.degrees(eq.alpha - corr))
    res = np.asarray(residual)
    return _result(
        "residual",
        "residual steady-state error after speed and course correction",
        std,
        std.residual,
        phi,
        f"exact settle point less the classical speed and latitude corrections at "
        f"{kn:g} kn, courses 0-315 deg in 45 deg steps, latitude {lat}",
        float(np.max(np.abs(res))),
        t=np.degrees(courses),
        error=res,
        band=std.residual.at(phi),
        wall_time=time.perf_counter() - start,
        model="equilibrium",
    )


def rolling_base(scenario: Scenario, latitude: float, period: float) -> Scenario:
    """The base of the rolling clause: at rest at ``latitude`` on heading 45 deg, rolling
    and pitching in phase, 5 deg each, with the compass at the height above the roll
    centre that makes its maximum horizontal acceleration 0.22 m/s^2.

    In phase, the deck swings about the diagonal axis by :math:`\\sqrt2 A`, and a point at
    height :math:`h` accelerates horizontally by :math:`\\sqrt2 A\\nu^2 h` at most
    (:math:`\\nu = 2\\pi/T`), so :math:`h = 0.22/(\\sqrt2 A \\nu^2)`: 2.3 m at 6 s,
    14.4 m at 15 s.
    """
    nu = 2.0 * math.pi / period
    height = ROLL_ACCELERATION / (math.sqrt(2.0) * ROLL_AMPLITUDE * nu**2)
    deck = tuple(Oscillation(axis, ROLL_AMPLITUDE, period) for axis in ("roll", "pitch"))
    base = replace(_at_rest(scenario, latitude).base, course=ROLL_HEADING)
    base = replace(base, oscillations=deck, lever_arm=(0.0, 0.0, height))
    return replace(scenario, base=base)


@dataclass(frozen=True)
class RollingScan:
    """The rolling clause's conditions over the whole period range, predicted by the
    periodic motion of the rolling compass
    (:func:`~gyrocompass.analysis.marine.rolling.rolling_error`).

    Attributes
    ----------
    periods
        The periods scanned, s.
    heading_error
        The predicted mean heading error (the periodic motion's mean azimuth less the
        heading corrections) at each period, deg.
    swing
        Half the peak-to-peak heading over the roll period, deg.
    worst_period
        The period of the largest ``|heading_error| + swing``, s.
    """

    periods: tuple[float, ...]
    heading_error: tuple[float, ...]
    swing: tuple[float, ...]
    worst_period: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "periods_s": list(self.periods),
            "predicted_heading_error_deg": list(self.heading_error),
            "predicted_swing_deg": list(self.swing),
            "worst_period_s": self.worst_period,
        }


def rolling_scan(scenario: Scenario, latitude: float) -> RollingScan:
    """Predict the settled heading error of the rolling clause's conditions
    (:func:`rolling_base`) at every period of 6-15 s in :data:`ROLL_SCAN_STEP` steps, from
    the periodic motion of the full equations (a few Newton steps a period).

    Raises
    ------
    PeriodicMotionError
        If the periodic motion is not found at some period.
    """
    lo, hi = ROLL_PERIODS
    periods = [float(p) for p in np.arange(lo, hi + 1e-9, ROLL_SCAN_STEP)]
    rest = replace(_at_rest(scenario, latitude), initial=InitialState())
    table = rolling_error_table(
        rest,
        periods,
        [ROLL_HEADING],
        roll=ROLL_AMPLITUDE,
        pitch=ROLL_AMPLITUDE,
        acceleration=ROLL_ACCELERATION,
    )
    mlg = scenario.instrument.pendulosity * scenario.earth.gravity
    correction = -scenario.instrument.damping.tilt / mlg * math.tan(latitude)
    error = np.degrees(table.array("mean")[:, 0] - correction)
    swing = np.degrees(table.array("swing")[:, 0])
    worst = periods[int(np.argmax(np.abs(error) + swing))]
    return RollingScan(tuple(periods), tuple(error.tolist()), tuple(swing.tolist()), worst)


def rolling_clause(
    scenario: Scenario, std: Standard, options: Options, progress: Progress | None
) -> ClauseResult:
    """Settling while rolling and pitching: the static run-up (same latitude, same
    heading error at switch-on) on the rolling base of :func:`rolling_base`, at 6 s, 15 s
    and the worst period of :func:`rolling_scan`; the measured value is the longest
    settling time.  The heading read is the instantaneous one (sampled each minute), roll
    included."""
    phi = _run_up_latitude(scenario, std)
    start = time.perf_counter()
    try:
        scan: RollingScan | None = rolling_scan(scenario, phi)
    except (InputError, ComputationError) as exc:
        scan, scan_note = None, f"the scan of periods found no periodic motion ({exc}); "
    periods = sorted({*ROLL_PERIODS, scan.worst_period} if scan else {*ROLL_PERIODS, 10.5})
    if scan is not None:
        worst = int(np.argmax(np.abs(scan.heading_error) + np.asarray(scan.swing)))
        scan_note = (
            f"periods 6-15 s scanned in {ROLL_SCAN_STEP:g}-s steps by the periodic motion: "
            f"predicted settled heading error {min(scan.heading_error):.3g} to "
            f"{max(scan.heading_error):.3g} deg, swing {min(scan.swing):.3g} to "
            f"{max(scan.swing):.3g} deg, worst at {scan.worst_period:g} s "
            f"({scan.heading_error[worst]:.3g} +- {scan.swing[worst]:.3g} deg); "
        )
    runs = []
    for period in periods:
        rolling = rolling_base(scenario, phi, period)
        runs.append(
            (
                _run_up(rolling, std.rolling.value, options.run_up_error, progress, options.model),
                period,
            )
        )
    band = std.settle_point.at(phi)

    def held(run: _RunUp) -> bool:
        return len(run.readings) == READINGS and bool(np.all(np.abs(run.readings) <= band))

    # A run that settles but then leaves the settle-point band did not settle.
    worst_run, period = max(runs, key=lambda r: (not held(r[0]), r[0].settled_at))
    times = ", ".join(f"{T:g} s: {r.settled_at / HOUR:.3g} h" for r, T in runs)
    cond = (
        f"run-up from a heading error of {math.degrees(options.run_up_error):g} deg at latitude "
        f"{math.degrees(phi):g} deg on heading 45 deg, roll and pitch in phase, "
        f"{math.degrees(ROLL_AMPLITUDE):g} deg, compass above the roll centre for "
        f"{ROLL_ACCELERATION:g} m/s^2 maximum horizontal acceleration; {scan_note}"
        f"simulated at {', '.join(f'{T:g}' for T in periods)} s; settled, and the ten 20-min "
        f"readings after it within the settle point limit {band:.3g} deg; settling times "
        f"{times}; plotted: {period:g} s"
    )
    extra: dict[str, Any] = {"details": {"scan": scan.to_dict() if scan else None}}
    extra["details"]["simulated_periods_s"] = periods
    if math.isfinite(worst_run.settled_at) and not held(worst_run):
        extra |= {
            "verdict": "fail",
            "note": f"at {period:g} s the readings after settling "
            f"left the {band:.3g}-deg settle-point band",
        }
    return _result(
        "rolling",
        "settling while rolling and pitching",
        std,
        std.rolling,
        phi,
        cond,
        worst_run.settled_at / HOUR,
        t=worst_run.t,
        error=worst_run.error,
        marker=worst_run.settled_at if math.isfinite(worst_run.settled_at) else None,
        wall_time=time.perf_counter() - start,
        band=band,
        model=_models({m for r, _ in runs for m in r.model.split(" and ")}),
        **extra,
    )


def _dynamic_clauses(
    scenario: Scenario,
    std: Standard,
    options: Options,
    progress: Callable[[str], Progress],
    out: list[ClauseResult] | None = None,
) -> list[ClauseResult]:
    """The manoeuvre and residual clauses, appended to ``out`` as each is done; returns
    ``out``."""
    out = [] if out is None else out
    phi = _manoeuvre_latitude(scenario, std, options)
    lat, kn = f"{math.degrees(phi):g} deg", std.speed / KNOT
    start = time.perf_counter()
    leg = Leg.speed_change(0.0, std.acceleration)
    t, err, used = _manoeuvre(
        scenario, std, phi, leg, std.speed, 0.0, progress("speed_change"), options.model
    )
    cond = (
        f"stop from {kn:g} kn on course north at {std.acceleration:g} m/s^2 at latitude {lat}, "
        "settled before; error after speed correction over the stop and one undamped period; "
        + std.conditions_note
    )
    out.append(
        _result(
            "speed_change",
            "error after a rapid speed change",
            std,
            std.speed_change,
            phi,
            cond,
            float(np.max(np.abs(err))),
            t=t,
            error=err,
            band=std.speed_change.value,
            wall_time=time.perf_counter() - start,
            model=used,
        )
    )
    start = time.perf_counter()
    leg = Leg.turn(math.pi, std.turn_rate)
    t, err, used = _manoeuvre(
        scenario, std, phi, leg, std.speed, 1e-9, progress("course_change"), options.model
    )
    cond = (
        f"180 deg turn from north to south at {math.degrees(std.turn_rate):g} deg/s and {kn:g} "
        f"kn at latitude {lat}, settled before; error after speed correction; "
        + std.conditions_note
    )
    out.append(
        _result(
            "course_change",
            "error after a 180 deg course change",
            std,
            std.course_change,
            phi,
            cond,
            float(np.max(np.abs(err))),
            t=t,
            error=err,
            band=std.course_change.value,
            wall_time=time.perf_counter() - start,
            model=used,
        )
    )
    out.append(residual_clause(scenario, std, phi))
    return out


def certify(
    scenario: Scenario,
    key: str = "a821",
    *,
    options: Options | None = None,
    progress: Callable[[str], Progress] | None = None,
) -> Certification:
    """Run every clause of the standard ``key`` on ``scenario``'s instrument.

    Parameters
    ----------
    scenario
        The instrument (rotor, pendulum, damping, parts) and Earth; its latitude is that
        of the manoeuvre clauses (capped at the standard's top latitude).
    key
        ``"a424"``, ``"a821"`` or ``"iso22090"``.
    options
        :class:`Options` (run-up heading error, latitude of the manoeuvres).
    progress
        ``progress(clause_key)`` returns the ``progress(t, t_end)`` callback of that
        clause's simulations.

    Returns
    -------
    Certification
        Every clause's conditions, limit, measured value, margin and verdict.  If a
        simulation is interrupted (Ctrl-C) or fails, the clauses completed before it are
        kept and ``stopped`` says where and why.

    Raises
    ------
    InputError
        An unknown standard, or an instrument that has no settle point (for instance a
        free gyroscope, ``pendulum.offset = 0``).
    """
    std = standard(key)
    opts = options or Options()
    if scenario.instrument.pendulosity <= 0.0:
        raise InputError(
            "certify needs a pendulous instrument (pendulum.offset > 0): a free gyroscope has "
            "no north-seeking moment; got offset 0"
        )
    equilibrium(_at_rest(scenario, std.max_latitude))  # no settle point: fail before work
    checks = stability(scenario, std, opts)
    if opts.model == "averaged" and any(not c.stable for c in checks):
        raise InputError(
            "--model averaged cannot certify an instrument whose nutation or slow mode grows "
            f"(it has no nutation to show): {next(c for c in checks if not c.stable).line()}; "
            "use --model auto or exact, or add a nutation damper (damping.inner_viscous)"
        )

    def quiet(_key: str) -> Progress | None:
        return None

    bars: Callable[[str], Any] = progress or quiet
    start = time.perf_counter()
    clauses: list[ClauseResult] = []
    try:
        _static_clauses(scenario, std, opts, bars, clauses)
        clauses.append(rolling_clause(scenario, std, opts, bars("rolling")))
        _dynamic_clauses(scenario, std, opts, bars, clauses)
    except (SimulationStoppedError, KeyboardInterrupt) as exc:
        # Keep the clauses completed; say where and why the suite stopped.  Ctrl-C
        # between two simulations reaches here as itself.
        if isinstance(exc, SimulationStoppedError):
            why = f"{exc} (status {exc.status})"
        else:
            why = "interrupted between two simulations"
        done = ", ".join(c.key for c in clauses) or "none"
        stopped = f"{why}; clauses completed before it: {done}"
        wall = time.perf_counter() - start
        return Certification(scenario, std, tuple(clauses), wall, stopped, checks)
    return Certification(scenario, std, tuple(clauses), time.perf_counter() - start, "", checks)

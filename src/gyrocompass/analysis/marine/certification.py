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
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.marine.clauses import (
    ClauseResult,
    Options,
    Progress,
    Provenance,
    SimulationStoppedError,
    _at_rest,
    _check,
    _heading_error,
    _manoeuvre_latitude,
    _result,
    provenance,
)
from gyrocompass.analysis.marine.envelope_cases import ClauseEnvelope, Envelope, TurnDirection
from gyrocompass.analysis.marine.rolling_scan import (
    RollingScan,
    rolling_base,
    rolling_clause,
    rolling_scan,
)
from gyrocompass.analysis.marine.schuler import manoeuvre_start, undamped_period
from gyrocompass.analysis.marine.settling import (
    CORRECTOR_FORMULAS,
    READING_STEP,
    Corrector,
    classical_latitude_error,
    speed_correction,
)
from gyrocompass.analysis.marine.stability_check import StabilityCheck, stability
from gyrocompass.analysis.marine.standards import (
    HOUR,
    KNOT,
    STANDARDS,
    Limit,
    Standard,
    standard,
)
from gyrocompass.analysis.marine.static_clauses import static_clauses
from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.model import (
    InputError,
    Leg,
    Scenario,
)
from gyrocompass.solvers import simulate

# How a run judged at one point of the envelope is labelled.
QUICK_NOTE = "quick run: each clause at one point of its envelope, not a certification"


@dataclass(frozen=True, eq=False)
class Certification:
    """Every clause of a standard run on one instrument.

    Attributes
    ----------
    clauses
        Each clause's result: over the envelope, its worst case (its conditions name
        it); in a quick run, the clause at one point.
    envelope
        Every case of each clause judged over the envelope
        (:func:`~gyrocompass.analysis.marine.envelope.certify_envelope`), in the order of
        ``clauses``; empty for a quick run (:func:`certify`), which is not a
        certification.
    envelope_conditions
        The envelope judged over, or None for a quick run.
    compensation
        ``"none"`` or ``"latitude"``: the instrument's ballistic compensation set for each
        latitude (:mod:`~gyrocompass.analysis.marine.compensation`).
    """

    scenario: Scenario
    standard: Standard
    clauses: tuple[ClauseResult, ...]
    wall_time: float
    stopped: str = ""
    stability: tuple[StabilityCheck, ...] = ()
    provenance: Provenance | None = None
    envelope: tuple[ClauseEnvelope, ...] = ()
    envelope_conditions: Envelope | None = None
    compensation: str = "none"

    @property
    def quick(self) -> bool:
        """True for a run at one point of each clause's envelope: not a certification."""
        return self.envelope_conditions is None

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
            "scope": "quick" if self.quick else "envelope",
            "compensation": self.compensation,
            "certification": not self.quick,
            "scope_note": QUICK_NOTE
            if self.quick
            else "each clause's worst case over its envelope",
            "stable": not self.unstable,
            "stability": [c.to_dict() for c in self.stability],
            "clauses": [c.to_dict() for c in self.clauses],
            "provenance": None if self.provenance is None else self.provenance.to_dict(),
            "envelope": None
            if self.envelope_conditions is None
            else {
                "conditions": self.envelope_conditions.to_dict(),
                "clauses": [e.to_dict() for e in self.envelope],
            },
        }


def _manoeuvre(
    scenario: Scenario,
    std: Standard,
    latitude: float,
    leg: Leg,
    start_speed: float,
    start_course: float,
    progress: Progress | None,
    model: str,
    corrector: Corrector = "exact",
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
    return run.t, _heading_error(begin, run, corrector), run.model


def residual_clause(
    scenario: Scenario, std: Standard, latitude: float, corrector: Corrector = "exact"
) -> ClauseResult:
    """The residual steady-state error after speed and course correction at the
    standard's speed: the exact settle point less the speed correction of ``corrector``
    (:func:`~gyrocompass.analysis.marine.settling.speed_correction`) and the classical
    latitude correction, worst over courses 0-315 deg in 45 deg steps."""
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
        speed = speed_correction(std.speed, k, phi, scenario.earth, corrector, eq.alpha)
        corr = float(speed) + (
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
        f"exact settle point less the speed correction ({CORRECTOR_FORMULAS[corrector]}) "
        f"and the classical latitude correction at {kn:g} kn, courses 0-315 deg in 45 deg "
        f"steps, latitude {lat}",
        float(np.max(np.abs(res))),
        t=np.degrees(courses),
        error=res,
        band=std.residual.at(phi),
        wall_time=time.perf_counter() - start,
        model="equilibrium",
    )


# A 180 deg turn is steered this short of the half circle, so that the shorter way round
# (how a leg turns) is the side asked for.
_HALF_TURN = math.pi - 1e-9


def _course_name(course: float) -> str:
    return f"{math.degrees(course) % 360.0:03.0f}"


def speed_change_clause(
    scenario: Scenario,
    std: Standard,
    latitude: float,
    options: Options,
    progress: Progress | None = None,
    *,
    stop: bool = True,
    course: float = 0.0,
) -> ClauseResult:
    """The error after a rapid speed change: a stop from the standard's speed (or, with
    ``stop=False``, a speed-up to it from rest) at its rate on ``course`` (rad) at
    ``latitude``, the compass settled before; the largest heading error after speed
    correction over the change and one undamped period after it."""
    kn = std.speed / KNOT
    start = time.perf_counter()
    leg = Leg.speed_change(0.0 if stop else std.speed, std.acceleration)
    begin_speed = std.speed if stop else 0.0
    t, err, used = _manoeuvre(
        scenario,
        std,
        latitude,
        leg,
        begin_speed,
        course,
        progress,
        options.model,
        options.corrector,
    )
    what = f"stop from {kn:g} kn" if stop else f"speed-up from rest to {kn:g} kn"
    cond = (
        f"{what} on course {_course_name(course)} at {std.acceleration:g} m/s^2 at latitude "
        f"{math.degrees(latitude):g} deg, settled before; error after speed correction over "
        "the change and one undamped period; " + std.conditions_note
    )
    return _result(
        "speed_change",
        "error after a rapid speed change",
        std,
        std.speed_change,
        latitude,
        cond,
        float(np.max(np.abs(err))),
        t=t,
        error=err,
        band=std.speed_change.value,
        marker=std.speed / std.acceleration,  # the end of the change
        wall_time=time.perf_counter() - start,
        model=used,
    )


def course_change_clause(
    scenario: Scenario,
    std: Standard,
    latitude: float,
    options: Options,
    progress: Progress | None = None,
    *,
    course: float = 0.0,
    direction: TurnDirection = "starboard",
) -> ClauseResult:
    """The error after a 180 deg course change at the standard's speed and rate of turn,
    from ``course`` (rad) to ``direction`` at ``latitude``, the compass settled before;
    the largest heading error after speed correction over the turn and one undamped
    period after it.  Its conditions state the turn's lateral acceleration
    :math:`v\\,\\dot K`."""
    if direction not in ("starboard", "port"):
        raise InputError(f"direction must be 'starboard' or 'port'; got {direction!r}")
    kn = std.speed / KNOT
    start = time.perf_counter()
    side = 1.0 if direction == "starboard" else -1.0
    leg = Leg.turn(course + side * _HALF_TURN, std.turn_rate)
    t, err, used = _manoeuvre(
        scenario,
        std,
        latitude,
        leg,
        std.speed,
        course,
        progress,
        options.model,
        options.corrector,
    )
    via = _course_name(course + side * math.pi / 2)
    cond = (
        f"180 deg turn to {direction} from {_course_name(course)} via {via} to "
        f"{_course_name(course + math.pi)} at {math.degrees(std.turn_rate):g} deg/s and {kn:g} "
        f"kn (lateral acceleration v dK/dt = {std.speed * std.turn_rate:.3g} m/s^2) at latitude "
        f"{math.degrees(latitude):g} deg, settled before; error after speed correction over "
        "the turn and one undamped period"
    )
    return _result(
        "course_change",
        "error after a 180 deg course change",
        std,
        std.course_change,
        latitude,
        cond,
        float(np.max(np.abs(err))),
        t=t,
        error=err,
        band=std.course_change.value,
        marker=math.pi / std.turn_rate,  # the end of the turn
        wall_time=time.perf_counter() - start,
        model=used,
    )


def _dynamic_clauses(
    scenario: Scenario,
    std: Standard,
    options: Options,
    progress: Callable[[str], Progress],
    out: list[ClauseResult] | None = None,
) -> list[ClauseResult]:
    """The manoeuvre and residual clauses at the manoeuvre latitude (a stop on course
    north, a turn from north to starboard), appended to ``out`` as each is done; returns
    ``out``."""
    out = [] if out is None else out
    phi = _manoeuvre_latitude(scenario, std, options)
    out.append(speed_change_clause(scenario, std, phi, options, progress("speed_change")))
    out.append(course_change_clause(scenario, std, phi, options, progress("course_change")))
    out.append(residual_clause(scenario, std, phi, options.corrector))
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
    prov = provenance(scenario, opts)
    start = time.perf_counter()
    clauses: list[ClauseResult] = []
    try:
        static_clauses(scenario, std, opts, bars, clauses)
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
        return Certification(scenario, std, tuple(clauses), wall, stopped, checks, prov)
    wall = time.perf_counter() - start
    return Certification(scenario, std, tuple(clauses), wall, "", checks, prov)


__all__ = [
    "HOUR",
    "KNOT",
    "QUICK_NOTE",
    "STANDARDS",
    "Certification",
    "ClauseResult",
    "Limit",
    "Options",
    "RollingScan",
    "SimulationStoppedError",
    "StabilityCheck",
    "Standard",
    "certify",
    "course_change_clause",
    "residual_clause",
    "rolling_base",
    "rolling_clause",
    "rolling_scan",
    "speed_change_clause",
    "stability",
    "standard",
]

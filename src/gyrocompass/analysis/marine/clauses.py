"""Running one clause of a standard on an instrument: its result, the choices the
standards leave open, the heading error read off the instrument and the run-up from
switch-on to the settle-point readings.

The heading error is :math:`\\alpha` less the corrections a navigator (or the compass's
correctors) applies: the classical speed error :math:`\\delta` for the ship's speed,
course and latitude and, for damping in tilt, the classical latitude error.  The
positive sense is west of north, as :math:`\\alpha`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.marine.settling import (
    READING_STEP,
    heading_corrections,
    settling_time,
)
from gyrocompass.analysis.marine.standards import (
    HOUR,
    Limit,
    Standard,
)
from gyrocompass.model import (
    InitialState,
    InputError,
    Scenario,
)
from gyrocompass.model.base import MAX_LATITUDE
from gyrocompass.model.scenario import MAX_TILT
from gyrocompass.solvers import Trajectory, simulate
from gyrocompass.solvers.averaged import MODELS

# Settle-point readings (A.424(XI) 2.4 / ISO 22090-1 3.11): ten at 20-min intervals.
READINGS, READING_INTERVAL = 10, 1200.0
Progress = Callable[[float, float], None]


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


def _run_up_latitude(scenario: Scenario, std: Standard) -> float:
    """The run-ups' latitude: the standard's top latitude, on the scenario's side."""
    return math.copysign(std.max_latitude, scenario.base.latitude or 1.0)


def _manoeuvre_latitude(scenario: Scenario, std: Standard, options: Options) -> float:
    """The manoeuvres' latitude: the option's or the scenario's, capped at the top."""
    phi = options.latitude if options.latitude is not None else scenario.base.latitude
    return math.copysign(min(abs(phi), std.max_latitude), phi)

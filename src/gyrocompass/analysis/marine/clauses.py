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
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.marine.settling import (
    CORRECTOR_FORMULAS,
    READING_STEP,
    Corrector,
    check_corrector,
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
        A time to mark on the plot, s, or None: the settling time of a run-up, the end
        of the stop or of the turn of a manoeuvre.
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
        Azimuth error at switch-on, rad (the repeatability run starts from minus it);
        the heading error read at switch-on is it less the correctors.
    latitude
        Latitude of the manoeuvre and residual-error clauses, rad; None: the scenario's,
        capped at the standard's top latitude.  The run-ups are at the top latitude.
    model
        ``"auto"`` (the averaged model where its validity rule holds, see
        :func:`gyrocompass.solvers.averaged.choose_model`), ``"exact"`` or
        ``"averaged"``, for every simulation of the suite.
    corrector
        The speed corrector the heading error is read with
        (:func:`~gyrocompass.analysis.marine.settling.speed_correction`): ``"exact"``
        (the tangent form at the true course), ``"manufacturer"`` (the sine form of
        manufacturers' tables at the compass heading), ``"manufacturer-course"`` (the
        sine at the true course) or ``"none"``.
    """

    run_up_error: float = math.radians(5.0)
    latitude: float | None = None
    model: str = "auto"
    corrector: Corrector = "exact"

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
        check_corrector(self.corrector)


def _heading_error(
    scenario: Scenario, trajectory: Trajectory, corrector: Corrector = "exact"
) -> NDArray[np.float64]:
    return np.degrees(trajectory.alpha - heading_corrections(scenario, trajectory, corrector))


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
    """A run-up's heading-error record (s, deg), when it settled (s, inf if never), the
    three readings that settled it and the ten settle-point readings after it (times s,
    values deg; empty if never settled) and the model it ran."""

    t: NDArray[np.float64]
    error: NDArray[np.float64]
    settled_at: float
    readings: NDArray[np.float64]
    model: str
    reading_times: NDArray[np.float64] = field(default_factory=lambda: np.empty(0))
    triple_times: NDArray[np.float64] = field(default_factory=lambda: np.empty(0))
    triple: NDArray[np.float64] = field(default_factory=lambda: np.empty(0))

    def readings_dict(self) -> dict[str, Any]:
        """The settling triple and the readings, with their times, mean and RMS, for a
        clause's ``details``."""
        out: dict[str, Any] = {
            "settled_h": self.settled_at / HOUR if math.isfinite(self.settled_at) else None,
            "settling_readings": [
                {"time_h": tt / HOUR, "error_deg": float(e)}
                for tt, e in zip(self.triple_times, self.triple, strict=True)
            ],
            "readings": [
                {"time_h": tt / HOUR, "error_deg": float(e)}
                for tt, e in zip(self.reading_times, self.readings, strict=True)
            ],
        }
        if len(self.readings):
            mean = float(np.mean(self.readings))
            out["readings_mean_deg"] = mean
            out["readings_rms_deg"] = float(np.sqrt(np.mean((self.readings - mean) ** 2)))
        return out


def _models(used: set[str]) -> str:
    return " and ".join(sorted(used, key=("exact", "averaged").index))


def _run_up(
    scenario: Scenario,
    deadline: float,
    alpha0: float,
    progress: Progress | None,
    model: str,
    corrector: Corrector = "exact",
) -> _RunUp:
    """Switch on at ``alpha0`` on the scenario's base; integrate an hour at a time until
    the ten settle-point readings after settling are in, or the deadline passes unsettled.
    Settled is judged on the whole record between the three readings
    (:func:`~gyrocompass.analysis.marine.settling.settling_time`, ``whole_record``)."""
    current = replace(scenario, initial=InitialState(alpha=alpha0))
    used: set[str] = set()
    ts: list[NDArray[np.float64]] = []
    errs: list[NDArray[np.float64]] = []
    t0 = 0.0
    need = (READINGS - 1) * READING_INTERVAL
    settled = None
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
        errs.append(_heading_error(current, run, corrector)[first:])
        t0 += HOUR
        t, err = np.concatenate(ts), np.concatenate(errs)
        if settled is None or not settled.settled:
            settled = settling_time(t, np.radians(err), whole_record=True)
        if settled.settled and t0 >= settled.time + need:
            break
        if not settled.settled and t0 >= deadline:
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
    if not settled.settled:
        return _RunUp(t, err, math.inf, np.empty(0), _models(used))
    at = settled.time
    times = at + READING_INTERVAL * np.arange(READINGS)
    idx = np.searchsorted(t, times - 1e-6)
    triple_times = at - settled.interval * np.arange(2.0, -1.0, -1.0)
    return _RunUp(
        t,
        err,
        at,
        err[idx],
        _models(used),
        t[idx],
        triple_times,
        np.degrees(np.asarray(settled.readings, dtype=np.float64)),
    )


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


@dataclass(frozen=True)
class Parameter:
    """One parameter of the instrument or the run, as a report prints it."""

    name: str
    value: float | str
    unit: str

    def text(self) -> str:
        value = f"{self.value:.6g}" if isinstance(self.value, float) else self.value
        return f"{self.name} = {value}{' ' + self.unit if self.unit else ''}"

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "value": self.value, "unit": self.unit}


def instrument_parameters(scenario: Scenario) -> tuple[Parameter, ...]:
    """The instrument of ``scenario`` with units: rotor, pendulum, every damping term
    that is set and the neglected parts switched on."""
    inst = scenario.instrument
    rotor = inst.rotor
    out = [
        Parameter("axial inertia C", rotor.axial_inertia, "kg m^2"),
        Parameter("equatorial inertia A", rotor.equatorial_inertia, "kg m^2"),
        Parameter("spin rate", rotor.spin_rate, "rad/s"),
        Parameter("angular momentum H", inst.angular_momentum, "N m s"),
        Parameter("pendulum offset l", inst.offset, "m"),
        Parameter("pendulosity m l", inst.pendulosity, "kg m"),
    ]
    units = {
        "tilt": ("damping in tilt c_t", "N m/rad"),
        "azimuth": ("damping in azimuth c_a", "N m s/rad"),
        "outer_viscous": ("outer gimbal viscous damping", "N m s/rad"),
        "inner_viscous": ("inner gimbal viscous damping", "N m s/rad"),
        "ballistic": ("liquid ballistic k_b", "N m/rad"),
        "ballistic_offset": ("ballistic link offset", ""),
        "ballistic_lag": ("ballistic lag", "s"),
    }
    for key, (name, unit) in units.items():
        value = float(getattr(inst.damping, key))
        if value != 0.0:
            out.append(Parameter(name, value, unit))
    if not any(getattr(inst.damping, key) for key in units):
        out.append(Parameter("damping", "none", ""))
    out.append(Parameter("neglected parts on", ", ".join(inst.parts.names()) or "none", ""))
    return tuple(out)


@dataclass(frozen=True)
class Provenance:
    """What a certification was computed with, for the report and the JSON.

    Attributes
    ----------
    corrector, corrector_formula
        The speed corrector (:attr:`Options.corrector`) and its formula.
    earth
        Rate, radius and gravity of the Earth model.
    solver, tolerance
        The exact model's integrator and its relative tolerance.
    instrument
        :func:`instrument_parameters`.
    version, commit, scenario_file, scenario_sha256
        The tool's version, the source's commit, the scenario file and its SHA-256: set
        by the command line (empty from Python unless given).
    """

    corrector: str
    corrector_formula: str
    earth: tuple[Parameter, ...]
    solver: str
    tolerance: float
    instrument: tuple[Parameter, ...]
    version: str = ""
    commit: str = ""
    scenario_file: str = ""
    scenario_sha256: str = ""

    def to_dict(self) -> dict[str, Any]:
        return {
            "corrector": self.corrector,
            "corrector_formula": self.corrector_formula,
            "earth": [p.to_dict() for p in self.earth],
            "solver": self.solver,
            "tolerance": self.tolerance,
            "instrument": [p.to_dict() for p in self.instrument],
            "version": self.version or None,
            "commit": self.commit or None,
            "scenario_file": self.scenario_file or None,
            "scenario_sha256": self.scenario_sha256 or None,
        }


def provenance(scenario: Scenario, options: Options) -> Provenance:
    """The :class:`Provenance` of a suite run on ``scenario`` with ``options`` (the
    version, commit and file left for the caller that knows them)."""
    earth = scenario.earth
    return Provenance(
        corrector=options.corrector,
        corrector_formula=CORRECTOR_FORMULAS[options.corrector],
        earth=(
            Parameter("rate", earth.rate, "rad/s"),
            Parameter("radius", earth.radius, "m"),
            Parameter("gravity", earth.gravity, "m/s^2"),
        ),
        solver=scenario.simulation.solver,
        tolerance=scenario.simulation.tolerance,
        instrument=instrument_parameters(scenario),
    )

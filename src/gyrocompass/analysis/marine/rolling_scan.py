"""The clause of settling while rolling and pitching: the whole range of roll periods
scanned by the periodic motion of the rolling compass, and the run-ups at its ends and
its worst period."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.marine.clauses import (
    READINGS,
    ClauseResult,
    Options,
    Progress,
    _at_rest,
    _models,
    _result,
    _run_up,
    _run_up_latitude,
    _RunUp,
)
from gyrocompass.analysis.marine.rolling import rolling_error_table
from gyrocompass.analysis.marine.standards import (
    HOUR,
    STANDARDS,
    DeckMotion,
    Standard,
)
from gyrocompass.model import (
    ComputationError,
    InitialState,
    InputError,
    Oscillation,
    Scenario,
)

# Settling while rolling and pitching (A.821(19) 4.2.1, ISO 22090-1 5.3.1): the motion
# is each standard's (Standard.deck_motion).  Where the standard allows any common
# period of a range, the range is scanned by the periodic motion of the rolling compass
# (gyrocompass.analysis.marine.rolling) in ROLL_SCAN_STEP steps, and the run-up is
# simulated at the two ends and at the worst period of the scan.
ROLL_PERIODS = (6.0, 15.0)
ROLL_SCAN_STEP = 0.25
ROLL_AMPLITUDE = math.radians(5.0)
ROLL_ACCELERATION = 0.22
# The heading of the rolling run-up: intercardinal, where roll and pitch rectify.
ROLL_HEADING = math.radians(45.0)
_A821_MOTION = STANDARDS["a821"].deck_motion


def compass_height(motion: DeckMotion, period: float | None = None) -> float:
    """The compass's height above the roll centre under ``motion`` (at the common
    ``period`` of a range motion), m.

    A point at height :math:`h` accelerates horizontally by :math:`h A_r\\nu_r^2`
    athwartships and :math:`h A_p\\nu_p^2` fore and aft, so by at most
    :math:`h\\sqrt{(A_r\\nu_r^2)^2 + (A_p\\nu_p^2)^2}`; :math:`h` is chosen to make that
    the motion's largest acceleration.  Roll and pitch of 5 deg in phase at one period
    (:math:`\\sqrt2 A\\nu^2 h = 0.22` m/s^2) put it at 1.626 m at 6 s and 10.160 m at
    15 s.
    """
    if motion.acceleration is None:
        return motion.height
    tr = period if motion.period_range is not None else motion.roll_period
    tp = period if motion.period_range is not None else motion.pitch_period
    assert tr is not None and tp is not None
    lateral = motion.roll * (2.0 * math.pi / tr) ** 2
    longitudinal = motion.pitch * (2.0 * math.pi / tp) ** 2
    return motion.acceleration / math.hypot(lateral, longitudinal)


def deck_oscillations(motion: DeckMotion, period: float | None = None) -> tuple[Oscillation, ...]:
    """The deck's oscillations under ``motion`` (at the common ``period`` of a range
    motion)."""
    out = []
    for axis, amplitude, own in (
        ("roll", motion.roll, motion.roll_period),
        ("pitch", motion.pitch, motion.pitch_period),
        ("yaw", motion.yaw, motion.yaw_period),
    ):
        if amplitude:
            chosen = period if motion.period_range is not None else own
            assert chosen is not None
            out.append(Oscillation(axis, amplitude, chosen))  # type: ignore[arg-type]
    return tuple(out)


def rolling_base(
    scenario: Scenario, latitude: float, period: float | None, motion: DeckMotion | None = None
) -> Scenario:
    """The base of the rolling clause: at rest at ``latitude`` on the motion's heading
    (45 deg), the deck moving as ``motion`` (default A.821(19)'s: roll and pitch in
    phase, 5 deg each, at ``period``), the compass at :func:`compass_height` above the
    roll centre.

    In phase, the deck swings about the diagonal axis by :math:`\\sqrt2 A` (7.07 deg for
    the 5 deg amplitude).
    """
    motion = motion or _A821_MOTION
    height = compass_height(motion, period)
    base = replace(_at_rest(scenario, latitude).base, course=motion.heading)
    base = replace(
        base, oscillations=deck_oscillations(motion, period), lever_arm=(0.0, 0.0, height)
    )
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


@dataclass(frozen=True)
class _Scanned:
    """The scan of roll periods (None if no periodic motion was found) and what the
    clause's conditions say of it."""

    scan: RollingScan | None
    note: str


def _spread(values: tuple[float, ...], what: str) -> str:
    """``values`` (deg) as a range, or as one value when the range is below the
    printed digits."""
    lo, hi = min(values), max(values)
    if f"{lo:.3g}" == f"{hi:.3g}":
        return f"{what} {lo:.3g} deg at every period (within {hi - lo:.2g} deg)"
    return f"{what} {lo:.3g} to {hi:.3g} deg"


def _scanned(scenario: Scenario, phi: float) -> _Scanned:
    """:func:`rolling_scan` at ``phi``, or the reason it found nothing, with its note."""
    try:
        scan: RollingScan | None = rolling_scan(scenario, phi)
    except (InputError, ComputationError) as exc:
        scan, scan_note = None, f"the scan of periods found no periodic motion ({exc}); "
    if scan is not None:
        worst = int(np.argmax(np.abs(scan.heading_error) + np.asarray(scan.swing)))
        scan_note = (
            f"periods 6-15 s scanned in {ROLL_SCAN_STEP:g}-s steps by the periodic motion: "
            f"{_spread(scan.heading_error, 'predicted settled heading error')}, "
            f"{_spread(scan.swing, 'swing')}, worst at {scan.worst_period:g} s "
            f"({scan.heading_error[worst]:.3g} +- {scan.swing[worst]:.3g} deg); "
        )
    return _Scanned(scan, scan_note)


@dataclass(frozen=True)
class _RollingRun:
    """One run-up on the rolling base: the run, its common period (None for a motion
    of fixed periods) and the compass's height."""

    run: _RunUp
    period: float | None
    height: float
    label: str


def _rolling_runs(
    scenario: Scenario,
    std: Standard,
    options: Options,
    progress: Progress | None,
    phi: float,
    periods: list[float | None],
) -> list[_RollingRun]:
    """The run-up on the rolling base at each of ``periods``."""
    motion = std.deck_motion
    runs = []
    for period in periods:
        rolling = rolling_base(scenario, phi, period, motion)
        run = _run_up(
            rolling,
            std.rolling.value,
            options.run_up_error,
            progress,
            options.model,
            options.corrector,
        )
        label = f"{period:g} s" if period is not None else motion.describe()
        runs.append(_RollingRun(run, period, compass_height(motion, period), label))
    return runs


def _roll_phases(motion: DeckMotion, period: float | None, times: NDArray[np.float64]) -> list:
    """The roll's phase at each reading time, deg (0: the deck level, rolling to
    starboard)."""
    roll_period = period if motion.period_range is not None else motion.roll_period
    assert roll_period is not None
    return [float(x) for x in np.mod(360.0 * np.asarray(times) / roll_period, 360.0)]


def _held(run: _RunUp, band: float) -> bool:
    """True if the run settled and its ten readings stayed within ``band`` (deg)."""
    return len(run.readings) == READINGS and bool(np.all(np.abs(run.readings) <= band))


def _rolling_details(
    scan: RollingScan | None, runs: list[_RollingRun], motion: DeckMotion, band: float
) -> dict[str, Any]:
    """The clause's ``details``: the scan, and per run-up its period, the compass's
    height, the settling triple and the readings with their times and roll phases."""
    out: dict[str, Any] = {"scan": scan.to_dict() if scan else None}
    out["simulated_periods_s"] = [r.period for r in runs]
    out["motion"] = motion.describe()
    out["band_deg"] = band
    out["reading"] = (
        "settled (three readings 30 min apart within 0.7 deg, the record between them "
        "too), and the ten 20-min readings after it within the band: the project's "
        "reading of the clause"
    )
    out["runs"] = []
    for r in runs:
        entry: dict[str, Any] = {
            "period_s": r.period,
            "motion": r.label,
            "height_m": r.height,
            "held": _held(r.run, band),
        }
        entry |= r.run.readings_dict()
        phases = _roll_phases(motion, r.period, r.run.reading_times)
        for reading, phase in zip(entry["readings"], phases, strict=True):
            reading["roll_phase_deg"] = phase
        out["runs"].append(entry)
    return out


def _rolling_conditions(
    options: Options,
    phi: float,
    motion: DeckMotion,
    scan_note: str,
    runs: list[_RollingRun],
    band: float,
    plotted: str,
) -> str:
    """The rolling clause's conditions, as reported."""
    heights = ", ".join(f"{r.height:.4g} m at {r.label}" for r in runs)
    tilt = math.degrees(math.hypot(motion.roll, motion.pitch))
    phase = (
        f"; in phase the deck tilts about the diagonal by sqrt(2) x "
        f"{math.degrees(motion.roll):g} = {tilt:.3g} deg"
        if motion.period_range is not None and motion.roll == motion.pitch
        else ""
    )
    accel = (
        f"compass above the roll centre for {motion.acceleration:g} m/s^2 largest "
        f"horizontal acceleration ({heights})"
        if motion.acceleration is not None
        else f"compass {motion.height:g} m above the roll centre"
    )
    times = ", ".join(
        f"{r.label}: {r.run.settled_at / HOUR:.3g} h"
        if math.isfinite(r.run.settled_at)
        else f"{r.label}: never"
        for r in runs
    )
    return (
        f"run-up from an azimuth error of {math.degrees(options.run_up_error):g} deg at "
        f"latitude {math.degrees(phi):g} deg on heading {math.degrees(motion.heading):g} deg, "
        f"{motion.describe()}{phase}, {accel}; {scan_note}"
        f"settled (three readings 30 min apart within 0.7 deg, the record between them too), "
        f"and the ten 20-min readings after it within {band:.3g} deg: the project's reading "
        f"of the clause; settling times {times}; plotted: {plotted}"
    )


def _failure(run: _RollingRun, band: float) -> str:
    """What failed in a run-up that settled but whose readings left ``band`` (deg)."""
    worst = int(np.argmax(np.abs(run.run.readings)))
    value = float(run.run.readings[worst])
    at = float(run.run.reading_times[worst]) / HOUR
    return (
        f"at {run.label} the ten readings after settling reached {abs(value):.3g} deg "
        f"({value:+.3g} deg at {at:.3g} h) against the {band:.3g}-deg band"
    )


def _unsettled(run: _RollingRun) -> str:
    """What a run-up that never settled did in its last hour."""
    t, err = run.run.t, run.run.error
    last = err[t >= t[-1] - HOUR]
    return (
        f"at {run.label} the run-up did not settle within the run: over its last hour the "
        f"heading error ranged {float(np.min(last)):.3g} to {float(np.max(last)):.3g} deg"
    )


def rolling_clause(
    scenario: Scenario, std: Standard, options: Options, progress: Progress | None
) -> ClauseResult:
    """Settling while rolling and pitching under the standard's deck motion
    (:attr:`Standard.deck_motion`): the static run-up (same latitude, same error at
    switch-on) on the rolling base of :func:`rolling_base`.  A motion of any period in a
    range is simulated at its ends and at the worst period of :func:`rolling_scan`; a
    motion of fixed periods once.  The measured value is the longest settling time; the
    clause fails if a run never settles or its ten readings after settling leave the
    motion's band.  The heading read is the instantaneous one (sampled each minute), roll
    included."""
    phi = _run_up_latitude(scenario, std)
    motion = std.deck_motion
    band = motion.band.at(phi)
    start = time.perf_counter()
    scan: RollingScan | None = None
    periods: list[float | None]
    if motion.period_range is not None:
        scanned = _scanned(scenario, phi)
        scan, scan_note = scanned.scan, scanned.note
        ends = set(motion.period_range)
        chosen = sorted({*ends, scan.worst_period} if scan else {*ends, sum(ends) / 2})
        periods = list(chosen)
    else:
        scan_note, periods = "", [None]
    runs = _rolling_runs(scenario, std, options, progress, phi, periods)
    # A run that settles but then leaves the band did not settle.
    worst = max(runs, key=lambda r: (not _held(r.run, band), r.run.settled_at))
    cond = _rolling_conditions(options, phi, motion, scan_note, runs, band, worst.label)
    extra: dict[str, Any] = {"details": _rolling_details(scan, runs, motion, band)}
    extra["details"]["plotted_run"] = next(n for n, r in enumerate(runs) if r is worst)
    if math.isfinite(worst.run.settled_at) and not _held(worst.run, band):
        extra |= {"verdict": "fail", "note": _failure(worst, band)}
    elif not math.isfinite(worst.run.settled_at):
        extra["note"] = _unsettled(worst)
    return _result(
        "rolling",
        "settling while rolling and pitching",
        std,
        std.rolling,
        phi,
        cond,
        worst.run.settled_at / HOUR,
        t=worst.run.t,
        error=worst.run.error,
        marker=worst.run.settled_at if math.isfinite(worst.run.settled_at) else None,
        wall_time=time.perf_counter() - start,
        band=band,
        model=_models({m for r in runs for m in r.run.model.split(" and ")}),
        **extra,
    )

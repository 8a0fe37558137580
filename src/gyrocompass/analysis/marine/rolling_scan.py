"""The clause of settling while rolling and pitching: the whole range of roll periods
scanned by the periodic motion of the rolling compass, and the run-ups at its ends and
its worst period."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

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
    Standard,
)
from gyrocompass.model import (
    ComputationError,
    InitialState,
    InputError,
    Oscillation,
    Scenario,
)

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


@dataclass(frozen=True)
class _Scanned:
    """The scan of roll periods (None if no periodic motion was found) and what the
    clause's conditions say of it."""

    scan: RollingScan | None
    note: str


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
            f"predicted settled heading error {min(scan.heading_error):.3g} to "
            f"{max(scan.heading_error):.3g} deg, swing {min(scan.swing):.3g} to "
            f"{max(scan.swing):.3g} deg, worst at {scan.worst_period:g} s "
            f"({scan.heading_error[worst]:.3g} +- {scan.swing[worst]:.3g} deg); "
        )
    return _Scanned(scan, scan_note)


def _rolling_runs(
    scenario: Scenario,
    std: Standard,
    options: Options,
    progress: Progress | None,
    phi: float,
    periods: list[float],
) -> list[tuple[_RunUp, float]]:
    """The run-up on the rolling base at each of ``periods``, with its period."""
    runs = []
    for period in periods:
        rolling = rolling_base(scenario, phi, period)
        runs.append(
            (
                _run_up(
                    rolling,
                    std.rolling.value,
                    options.run_up_error,
                    progress,
                    options.model,
                    options.corrector,
                ),
                period,
            )
        )
    return runs


def _rolling_conditions(
    options: Options,
    phi: float,
    scan_note: str,
    periods: list[float],
    band: float,
    times: str,
    period: float,
) -> str:
    """The rolling clause's conditions, as reported."""
    return (
        f"run-up from a heading error of {math.degrees(options.run_up_error):g} deg at latitude "
        f"{math.degrees(phi):g} deg on heading 45 deg, roll and pitch in phase, "
        f"{math.degrees(ROLL_AMPLITUDE):g} deg, compass above the roll centre for "
        f"{ROLL_ACCELERATION:g} m/s^2 maximum horizontal acceleration; {scan_note}"
        f"simulated at {', '.join(f'{T:g}' for T in periods)} s; settled, and the ten 20-min "
        f"readings after it within the settle point limit {band:.3g} deg; settling times "
        f"{times}; plotted: {period:g} s"
    )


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
    scanned = _scanned(scenario, phi)
    scan = scanned.scan
    periods = sorted({*ROLL_PERIODS, scan.worst_period} if scan else {*ROLL_PERIODS, 10.5})
    runs = _rolling_runs(scenario, std, options, progress, phi, periods)
    band = std.settle_point.at(phi)

    def held(run: _RunUp) -> bool:
        return len(run.readings) == READINGS and bool(np.all(np.abs(run.readings) <= band))

    # A run that settles but then leaves the settle-point band did not settle.
    worst_run, period = max(runs, key=lambda r: (not held(r[0]), r[0].settled_at))
    times = ", ".join(f"{T:g} s: {r.settled_at / HOUR:.3g} h" for r, T in runs)
    cond = _rolling_conditions(options, phi, scanned.note, periods, band, times, period)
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

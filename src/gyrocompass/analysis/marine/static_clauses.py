"""The static clauses of a standard, run on a level base at rest at its top latitude: the
settling time from switch-on, the settle point error and the readings' RMS about it, and
the repeatability of the settle point from a second run-up (from the opposite heading
error).  The suite that runs them with the other clauses is
:mod:`gyrocompass.analysis.marine.certification`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np

from gyrocompass.analysis.marine.clauses import (
    ClauseResult,
    Options,
    Progress,
    _at_rest,
    _result,
    _run_up,
    _run_up_latitude,
    _RunUp,
)
from gyrocompass.analysis.marine.standards import (
    HOUR,
    Standard,
)
from gyrocompass.model import (
    Scenario,
)


def static_clauses(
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
    run = _settling_clause(rest, std, options, phi, progress("settling"), out)
    out.extend(reading_results(std, phi, run, _readings_condition(phi)))
    if len(run.readings) == 0:
        out.append(
            _result(
                "repeatability",
                "repeatability of the settle point",
                std,
                std.repeatability,
                phi,
                _readings_condition(phi),
                math.inf,
                verdict="fail",
                note="not settled within the run, so no readings",
                model=run.model,
            )
        )
        return out
    mean = float(np.mean(run.readings))
    _repeatability_clause(rest, std, options, phi, progress("repeatability"), mean, out)
    return out


#: "Settled" as the static clauses judge it (their conditions say so).
SETTLED = (
    "settled: three readings 30 min apart within 0.7 deg, and the record between them "
    "(read each minute) within the band too (the project's reading: a 30-min sampling "
    "of the 84-min swing alone can fall within 0.7 deg while it swings by degrees)"
)


def _readings_condition(phi: float) -> str:
    """How the settle point's readings are taken at latitude ``phi``."""
    lat = math.degrees(phi)
    return f"mean of 10 readings at 20-min intervals after settling, latitude {lat:g} deg"


def _settling_clause(
    rest: Scenario,
    std: Standard,
    options: Options,
    phi: float,
    progress: Progress,
    out: list[ClauseResult],
) -> _RunUp:
    """The run-up from switch-on and the settling time it shows, appended to ``out``;
    returns the run-up, whose readings the next clauses judge."""
    start = time.perf_counter()
    run = _run_up(
        rest, std.settling.value, options.run_up_error, progress, options.model, options.corrector
    )
    wall = time.perf_counter() - start
    cond = (
        f"run-up from an azimuth error of {math.degrees(options.run_up_error):g} deg "
        f"({_switch_on(run)}) on a level base at rest at latitude {math.degrees(phi):g} deg; "
        + SETTLED
    )
    out.append(settling_result(std, phi, run, cond, wall_time=wall))
    return run


def _switch_on(run: _RunUp) -> str:
    """The heading error at switch-on, which the latitude corrector moves off the
    azimuth error."""
    return f"heading error {float(run.error[0]):+.3g} deg at switch-on after the correctors"


def settling_result(
    std: Standard, phi: float, run: _RunUp, conditions: str, *, wall_time: float = 0.0
) -> ClauseResult:
    """The settling-time clause of one run-up at latitude ``phi``, the settling triple
    and the readings behind it in its details."""
    return _result(
        "settling",
        "settling time (static)",
        std,
        std.settling,
        phi,
        conditions,
        run.settled_at / HOUR,
        t=run.t,
        error=run.error,
        marker=run.settled_at if math.isfinite(run.settled_at) else None,
        wall_time=wall_time,
        model=run.model,
        details=run.readings_dict(),
    )


def reading_results(
    std: Standard, phi: float, run: _RunUp, conditions: str
) -> tuple[ClauseResult, ClauseResult]:
    """The settle point error and the readings' RMS about their mean of one run-up
    (both failed, measured infinite, if it never settled)."""
    if len(run.readings) == 0:
        unsettled = {
            "verdict": "fail",
            "note": "not settled within the run, so no readings",
            "model": run.model,
        }
        return (
            _result(
                "settle_point",
                "settle point error",
                std,
                std.settle_point,
                phi,
                conditions,
                math.inf,
                **unsettled,
            ),
            _result(
                "settle_rms",
                "RMS of the readings about their mean",
                std,
                std.settle_rms,
                phi,
                conditions,
                math.inf,
                **unsettled,
            ),
        )
    mean = float(np.mean(run.readings))
    rms = float(np.sqrt(np.mean((run.readings - mean) ** 2)))
    point = _result(
        "settle_point",
        "settle point error",
        std,
        std.settle_point,
        phi,
        conditions,
        abs(mean),
        t=run.t,
        error=run.error,
        band=std.settle_point.at(phi),
        marker=run.settled_at,
        model=run.model,
        details=run.readings_dict(),
    )
    spread = _result(
        "settle_rms",
        "RMS of the readings about their mean",
        std,
        std.settle_rms,
        phi,
        conditions,
        rms,
        model=run.model,
        details=run.readings_dict(),
    )
    return point, spread


def _repeatability_clause(
    rest: Scenario,
    std: Standard,
    options: Options,
    phi: float,
    progress: Progress,
    mean: float,
    out: list[ClauseResult],
) -> None:
    """A second run-up from the opposite heading error and the difference of the two
    settle points (``mean`` the first one's, rad), appended to ``out``."""
    start = time.perf_counter()
    other = _run_up(
        rest, std.settling.value, -options.run_up_error, progress, options.model, options.corrector
    )
    wall = time.perf_counter() - start
    cond = (
        f"second run-up from an azimuth error of {-math.degrees(options.run_up_error):g} deg "
        f"({_switch_on(other)}); difference of the two settle point headings"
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
        return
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
            details=other.readings_dict(),
        )
    )

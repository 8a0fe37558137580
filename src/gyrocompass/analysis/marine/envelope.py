"""A standard's clauses judged over its whole envelope: every latitude from the equator to
the clause's top latitude, switch-on azimuths all round, both turn directions from
several courses, stops and speed-ups.  Each clause's verdict is that of its worst case,
and the worst case is named.

Every case is one run of the single-point clause (:mod:`~gyrocompass.analysis.marine.
certification`, :mod:`~gyrocompass.analysis.marine.static_clauses`,
:mod:`~gyrocompass.analysis.marine.rolling_scan`) at the case's conditions, so the
envelope's worst case is, by construction, the worst of those runs.  With the averaged
model (where its rule holds) a run-up of hours takes a few hundredths of a second; the
rolling clause's scan of roll periods dominates the envelope's time.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from gyrocompass.analysis.marine.certification import (
    Certification,
    course_change_clause,
    residual_clause,
    speed_change_clause,
)
from gyrocompass.analysis.marine.clauses import (
    ClauseResult,
    Options,
    Progress,
    SimulationStoppedError,
    _at_rest,
    _result,
    _run_up,
    _RunUp,
    provenance,
)
from gyrocompass.analysis.marine.compensation import (
    Compensation,
    check_compensation,
    latitude_compensated,
)
from gyrocompass.analysis.marine.envelope_cases import (
    COURSES,
    LATITUDE_STEP,
    SWITCH_ON_AZIMUTHS,
    ClauseEnvelope,
    Envelope,
    EnvelopeCase,
)
from gyrocompass.analysis.marine.rolling_scan import rolling_clause
from gyrocompass.analysis.marine.stability_check import StabilityCheck, stability
from gyrocompass.analysis.marine.standards import Standard, standard
from gyrocompass.analysis.marine.static_clauses import (
    SETTLED,
    reading_results,
    settling_result,
)
from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.model import InputError, Scenario


def _severity(c: ClauseResult) -> tuple[bool, float]:
    """Sort key of the worst case: a failure first, then the smallest margin (a run that
    never settles has margin -inf)."""
    return (c.verdict != "fail", c.margin if not math.isnan(c.margin) else -math.inf)


# The clauses judged on the run-ups from switch-on at rest.
_STATIC = ("settling", "settle_point", "settle_rms", "repeatability")


@dataclass
class _Judged:
    """The cases of a clause as they come in, and the full result of the worst so far."""

    key: str
    cases: list[EnvelopeCase]
    worst: ClauseResult | None = None
    worst_index: int = 0

    def add(self, latitude: float, case: str, result: ClauseResult) -> None:
        self.cases.append(
            EnvelopeCase(
                latitude,
                case,
                result.measured,
                result.limit,
                result.margin,
                result.unit,
                result.verdict,
            )
        )
        if self.worst is None or _severity(result) < _severity(self.worst):
            self.worst, self.worst_index = result, len(self.cases) - 1

    def clause(self, envelope_note: str) -> tuple[ClauseResult, ClauseEnvelope]:
        """The worst case's result, its conditions naming it as the worst of the
        envelope, and the envelope's table."""
        assert self.worst is not None
        w = self.cases[self.worst_index]
        named = (
            f"worst of {len(self.cases)} cases over {envelope_note}: latitude "
            f"{math.degrees(w.latitude):g} deg, {w.case}; "
        )
        result = replace(self.worst, conditions=named + self.worst.conditions)
        return result, ClauseEnvelope(self.key, tuple(self.cases), self.worst_index)


@dataclass(frozen=True)
class _AtLatitude:
    """The instrument a clause is run with at each latitude of the envelope: the
    scenario's own, or with its control gain set for the latitude (``compensation``)."""

    scenario: Scenario
    compensation: Compensation

    def __call__(self, latitude: float) -> tuple[float, Scenario]:
        """``latitude`` on the scenario's side of the equator, and the scenario there."""
        phi = math.copysign(latitude, self.scenario.base.latitude or 1.0)
        if self.compensation == "latitude":
            return phi, latitude_compensated(self.scenario, phi)
        return phi, self.scenario


def _azimuth(a: float) -> str:
    return f"switch-on azimuth {math.degrees(a):+g} deg"


def _settling_case(std: Standard, phi: float, a: float, run: _RunUp) -> ClauseResult:
    cond = (
        f"run-up from a switch-on azimuth of {math.degrees(a):+g} deg on a level base at rest "
        f"at latitude {math.degrees(phi):g} deg; " + SETTLED
    )
    return settling_result(std, phi, run, cond)


def _reading_cases(
    std: Standard, phi: float, a: float, run: _RunUp
) -> tuple[ClauseResult, ClauseResult]:
    """The settle point error and the readings' RMS of one run-up (failed, measured inf,
    if it never settled)."""
    cond = (
        f"mean of 10 readings at 20-min intervals after settling from a switch-on azimuth of "
        f"{math.degrees(a):+g} deg, latitude {math.degrees(phi):g} deg"
    )
    return reading_results(std, phi, run, cond)


def _repeatability_case(
    std: Standard, phi: float, runs: Sequence[tuple[float, _RunUp]]
) -> tuple[str, ClauseResult]:
    """The largest difference of the settle points of the run-ups at one latitude from
    every switch-on azimuth (failed if one never settled)."""
    cond = (
        "difference of the settle point headings of the run-ups from the switch-on azimuths "
        f"{', '.join(f'{math.degrees(a):+g}' for a, _ in runs)} deg at latitude "
        f"{math.degrees(phi):g} deg (the largest pair)"
    )
    unsettled = [a for a, r in runs if len(r.readings) == 0]
    if unsettled:
        a = unsettled[0]
        run = dict(runs)[a]
        return _azimuth(a) + " did not settle", _result(
            "repeatability",
            "repeatability of the settle point",
            std,
            std.repeatability,
            phi,
            cond,
            math.inf,
            verdict="fail",
            note=f"the run-up from {math.degrees(a):+g} deg did not settle",
            t=run.t,
            error=run.error,
            model=run.model,
        )
    means = [(a, float(np.mean(r.readings))) for a, r in runs]
    (a_lo, lo), (a_hi, hi) = min(means, key=lambda m: m[1]), max(means, key=lambda m: m[1])
    run = dict(runs)[a_hi]
    case = (
        f"switch-on azimuths {math.degrees(a_lo):+g} and {math.degrees(a_hi):+g} deg"
        if len(runs) > 1
        else _azimuth(a_hi)
    )
    return case, _result(
        "repeatability",
        "repeatability of the settle point",
        std,
        std.repeatability,
        phi,
        cond,
        hi - lo,
        t=run.t,
        error=run.error,
        marker=run.settled_at,
        model=run.model,
        details=run.readings_dict(),
    )


def _static(
    at: _AtLatitude,
    std: Standard,
    envelope: Envelope,
    options: Options,
    progress: Progress | None,
) -> list[_Judged]:
    """The settling, settle point, RMS and repeatability clauses over the latitudes and
    switch-on azimuths."""
    judged = {
        k: _Judged(k, []) for k in ("settling", "settle_point", "settle_rms", "repeatability")
    }
    total, done = len(envelope.latitudes) * len(envelope.switch_on_azimuths), 0
    for lat in envelope.latitudes:
        phi, scenario = at(lat)
        rest = _at_rest(scenario, phi)
        runs = []
        for a in envelope.switch_on_azimuths:
            run = _run_up(rest, std.settling.value, a, None, options.model, options.corrector)
            runs.append((a, run))
            judged["settling"].add(phi, _azimuth(a), _settling_case(std, phi, a, run))
            point, spread = _reading_cases(std, phi, a, run)
            judged["settle_point"].add(phi, _azimuth(a), point)
            judged["settle_rms"].add(phi, _azimuth(a), spread)
            done += 1
            if progress is not None:
                progress(done, total)
        case, result = _repeatability_case(std, phi, runs)
        judged["repeatability"].add(phi, case, result)
    return list(judged.values())


def _rolling(
    at: _AtLatitude,
    std: Standard,
    envelope: Envelope,
    options: Options,
    progress: Progress | None,
) -> _Judged:
    """The rolling clause (its scan of roll periods and its run-ups) at every latitude,
    from the options' switch-on azimuth."""
    judged = _Judged("rolling", [])
    for i, lat in enumerate(envelope.latitudes):
        # The clause runs at its standard's top latitude: here, at each of the envelope's.
        phi, scenario = at(lat)
        result = rolling_clause(scenario, replace(std, max_latitude=lat), options, None)
        judged.add(phi, _azimuth(options.run_up_error), result)
        if progress is not None:
            progress(i + 1, len(envelope.latitudes))
    return judged


def _over_cases(
    key: str,
    at: _AtLatitude,
    cases: Sequence[tuple[Any, ...]],
    clause: Callable[..., tuple[str, ClauseResult]],
    progress: Progress | None,
) -> _Judged:
    """A clause run at each of ``cases`` (a latitude and the clause's own arguments),
    each named by what ``clause`` returns beside its result."""
    judged = _Judged(key, [])
    for i, (lat, *args) in enumerate(cases):
        phi, scenario = at(lat)
        name, result = clause(scenario, phi, *args)
        judged.add(phi, name, result)
        if progress is not None:
            progress(i + 1, len(cases))
    return judged


def _speed_changes(
    at: _AtLatitude,
    std: Standard,
    envelope: Envelope,
    options: Options,
    progress: Progress | None,
) -> _Judged:
    def clause(scenario: Scenario, phi: float, course: float, stop: bool) -> tuple[str, Any]:
        result = speed_change_clause(scenario, std, phi, options, stop=stop, course=course)
        return f"{'stop' if stop else 'speed-up'} on course {_bearing(course)}", result

    cases = [
        (lat, k, s)
        for lat in envelope.latitudes
        for k in envelope.speed_courses
        for s in envelope.stops
    ]
    return _over_cases("speed_change", at, cases, clause, progress)


def _course_changes(
    at: _AtLatitude,
    std: Standard,
    envelope: Envelope,
    options: Options,
    progress: Progress | None,
) -> _Judged:
    def clause(scenario: Scenario, phi: float, course: float, direction: Any) -> tuple[str, Any]:
        result = course_change_clause(
            scenario, std, phi, options, course=course, direction=direction
        )
        return f"turn to {direction} from {_bearing(course)}", result

    cases = [
        (lat, k, d)
        for lat in envelope.latitudes
        for k in envelope.turn_courses
        for d in envelope.turn_directions
    ]
    return _over_cases("course_change", at, cases, clause, progress)


def _bearing(course: float) -> str:
    """A course as three digits of degrees, ``000`` to ``359``."""
    return f"{math.degrees(course) % 360:03.0f}"


def _residuals(at: _AtLatitude, std: Standard, envelope: Envelope, options: Options) -> _Judged:
    judged = _Judged("residual", [])
    for lat in envelope.latitudes:
        phi, scenario = at(lat)
        residual = residual_clause(scenario, std, phi, options.corrector)
        judged.add(phi, "worst of courses 000-315", residual)
    return judged


def _stability(
    at: _AtLatitude, std: Standard, envelope: Envelope, options: Options
) -> tuple[StabilityCheck, ...]:
    """The instrument's linear stability at rest at every latitude of the envelope."""
    out = []
    for lat in envelope.latitudes:
        phi, scenario = at(lat)
        # The check at the run-ups' latitude, here each of the envelope's.
        out.append(
            stability(scenario, replace(std, max_latitude=lat), replace(options, latitude=phi))[0]
        )
    return tuple(out)


def _note(envelope: Envelope) -> str:
    lats = [math.degrees(x) for x in envelope.latitudes]
    return f"the envelope (latitudes {', '.join(f'{x:g}' for x in lats)} deg)"


def certify_envelope(
    scenario: Scenario,
    key: str = "a821",
    *,
    envelope: Envelope | None = None,
    options: Options | None = None,
    progress: Callable[[str], Progress] | None = None,
    clauses: Collection[str] | None = None,
    compensation: Compensation = "none",
) -> Certification:
    """Judge every clause of the standard ``key`` over its envelope.

    Parameters
    ----------
    scenario
        The instrument and Earth (its base's latitude gives only the side of the
        equator).
    key
        ``"a424"``, ``"a821"`` or ``"iso22090"``.
    envelope
        The conditions judged over; default :meth:`Envelope.whole` of the standard.
    options
        The model (``options.model``) and the rolling clause's switch-on azimuth
        (``options.run_up_error``); ``options.latitude`` is not used (every latitude of
        the envelope is run).
    progress
        ``progress(clause_key)`` returns a ``progress(done, total)`` callback counting
        that clause's cases.
    clauses
        Only these clauses (keys of :meth:`Standard.limits`; the four static clauses,
        which judge the same run-ups, are run together if any is asked); default every
        clause.
    compensation
        ``"none"``: the scenario's instrument at every latitude; ``"latitude"``: its
        control gain set for each latitude (:func:`~gyrocompass.analysis.marine.
        compensation.latitude_compensated`, the corrector a navigator sets).

    Returns
    -------
    Certification
        Each clause's worst case over the envelope (its conditions name it) and, in
        ``envelope``, every case of every clause.  If a simulation is interrupted or
        fails, the clauses completed before it are kept and ``stopped`` says where.

    Raises
    ------
    InputError
        As :func:`~gyrocompass.analysis.marine.certification.certify`, or a latitude of
        the envelope above the standard's top latitude.
    """
    std = standard(key)
    env = envelope or Envelope.whole(std)
    opts = options or Options()
    wanted = set(std.limits()) if clauses is None else set(clauses)
    if unknown := sorted(wanted - set(std.limits())):
        raise InputError(
            f"clauses must be among {', '.join(std.limits())}; got {', '.join(unknown)}"
        )
    top = max(abs(x) for x in env.latitudes)
    if top > std.max_latitude + 1e-12:
        raise InputError(
            f"the envelope's latitudes must be at most the standard's top latitude "
            f"{math.degrees(std.max_latitude):g} deg; got {math.degrees(top):g} deg"
        )
    if scenario.instrument.pendulosity <= 0.0:
        raise InputError(
            "certify needs a pendulous instrument (pendulum.offset > 0): a free gyroscope has "
            "no north-seeking moment; got offset 0"
        )
    at = _AtLatitude(scenario, check_compensation(compensation))
    phi_top, at_top = at(top)
    equilibrium(_at_rest(at_top, phi_top))  # no settle point: fail before work
    checks = _stability(at, std, env, opts)
    if opts.model == "averaged" and any(not c.stable for c in checks):
        raise InputError(
            "--model averaged cannot certify an instrument whose nutation or slow mode grows "
            f"(it has no nutation to show): {next(c for c in checks if not c.stable).line()}; "
            "use --model auto or exact, or add a nutation damper (damping.inner_viscous)"
        )
    bars: Callable[[str], Progress | None] = progress or (lambda _key: None)
    note = _note(env)
    start = time.perf_counter()
    results: list[ClauseResult] = []
    tables: list[ClauseEnvelope] = []

    def keep(judged: _Judged) -> None:
        result, table = judged.clause(note)
        results.append(result)
        tables.append(table)

    try:
        if wanted & set(_STATIC):
            for judged in _static(at, std, env, opts, bars("settling")):
                keep(judged)
        if "rolling" in wanted:
            keep(_rolling(at, std, env, opts, bars("rolling")))
        if "speed_change" in wanted:
            keep(_speed_changes(at, std, env, opts, bars("speed_change")))
        if "course_change" in wanted:
            keep(_course_changes(at, std, env, opts, bars("course_change")))
        if "residual" in wanted:
            keep(_residuals(at, std, env, opts))
    except (SimulationStoppedError, KeyboardInterrupt) as exc:
        if isinstance(exc, SimulationStoppedError):
            why = f"{exc} (status {exc.status})"
        else:
            why = "interrupted between two simulations"
        done = ", ".join(c.key for c in results) or "none"
        stopped = f"{why}; clauses completed before it: {done}"
    else:
        stopped = ""
    return Certification(
        scenario,
        std,
        tuple(results),
        time.perf_counter() - start,
        stopped,
        checks,
        provenance=provenance(scenario, opts),
        envelope=tuple(tables),
        envelope_conditions=env,
        compensation=at.compensation,
    )


__all__ = [
    "COURSES",
    "LATITUDE_STEP",
    "SWITCH_ON_AZIMUTHS",
    "ClauseEnvelope",
    "Envelope",
    "EnvelopeCase",
    "certify_envelope",
]

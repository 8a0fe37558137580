"""The certification envelope: each clause judged at its worst case over latitudes,
switch-on azimuths, turn directions and starting courses, stops and speed-ups; the worst
case checked against direct runs of the clause at the envelope's points."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gyrocompass import simulate
from gyrocompass.analysis.marine.certification import (
    Certification,
    Options,
    course_change_clause,
    speed_change_clause,
    standard,
)
from gyrocompass.analysis.marine.envelope import Envelope, certify_envelope
from gyrocompass.analysis.marine.schuler import undamped_period
from gyrocompass.analysis.marine.settling import (
    heading_corrections,
    settling_time,
    simulated_settling,
)
from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.io import load_scenario
from gyrocompass.model import InitialState, InputError, Leg, Scenario

EXAMPLE = Path(__file__).resolve().parents[3] / "examples" / "certify.toml"
A821 = standard("a821")
LATITUDES = (45.0, 70.0)
AZIMUTHS = (5.0, -20.0)
COURSES = (0.0, 90.0)


@pytest.fixture(scope="module")
def scenario() -> Scenario:
    return load_scenario(EXAMPLE)


@pytest.fixture(scope="module")
def small(scenario: Scenario) -> Certification:
    """A821 over a small envelope of the example instrument (Schuler-tuned at 45 deg):
    the design latitude and the top one, two switch-on azimuths, turns from north and east
    to both sides, a stop and a speed-up on course north (about 1 s of CPU)."""
    envelope = Envelope(
        latitudes=tuple(math.radians(x) for x in LATITUDES),
        switch_on_azimuths=tuple(math.radians(a) for a in AZIMUTHS),
        turn_courses=tuple(math.radians(k) for k in COURSES),
        speed_courses=(0.0,),
    )
    # The rolling clause, the rolling clause's scan of periods at each latitude (5 s each),
    # is left out: it is the single-point clause at each latitude.
    keys = [k for k in A821.limits() if k != "rolling"]
    return certify_envelope(scenario, "a821", envelope=envelope, clauses=keys)


def _clause(cert: Certification, key: str) -> int:
    return [c.key for c in cert.clauses].index(key)


def _direct_turn(scenario: Scenario, latitude: float, course: float, side: float) -> float:
    """The largest heading error of a 180 deg turn at A.821's speed and rate, built from
    the model's API alone: settled before the turn, one undamped period after it, sampled
    as the clause samples (every min(60 s, turn/20))."""
    base = replace(
        scenario.base, latitude=latitude, speed=A821.speed, course=course, follow_latitude=False
    )
    eq = equilibrium(replace(scenario, base=base))
    leg = Leg.turn(course + side * (math.pi - 1e-9), A821.turn_rate)
    start = replace(
        scenario,
        base=replace(base, legs=(leg,)),
        initial=InitialState(alpha=eq.alpha, beta=eq.beta),
    )
    turn = (math.pi - 1e-9) / A821.turn_rate
    window = turn + undamped_period(scenario.instrument, scenario.earth, latitude)
    step = max(1.0, min(60.0, turn / 20.0))
    run = simulate(start, duration=window, output_step=step, model="auto")
    assert run.completed
    return float(np.max(np.abs(np.degrees(run.alpha - heading_corrections(start, run)))))


def test_the_worst_turn_is_the_worst_of_direct_runs(
    scenario: Scenario, small: Certification
) -> None:
    i = _clause(small, "course_change")
    direct = {
        (lat, k, side): _direct_turn(scenario, math.radians(lat), math.radians(k), side)
        for lat in LATITUDES
        for k in COURSES
        for side in (1.0, -1.0)
    }
    table = small.envelope[i]
    assert len(table.cases) == len(direct) == 8
    # The same equations, model and sampling: the envelope's figures are those runs'
    # (1e-6 deg: the runs are repeated, not compared across integrators).
    measured = sorted(c.measured for c in table.cases)
    assert measured == pytest.approx(sorted(direct.values()), abs=1e-6)
    assert small.clauses[i].measured == pytest.approx(max(direct.values()), abs=1e-6)
    worst = max(direct, key=direct.__getitem__)
    assert math.degrees(table.worst_case.latitude) == pytest.approx(worst[0])
    # At 70 deg the turn to port from north (14.7 deg) is worse than the turn to
    # starboard the single-point run makes (12.0 deg, the figure).
    assert worst == (70.0, 0.0, -1.0)
    assert table.worst_case.case == "turn to port from 000"
    assert direct[(70.0, 0.0, 1.0)] == pytest.approx(11.99, abs=0.01)
    assert "latitude 70 deg, turn to port from 000" in small.clauses[i].conditions


def test_settling_over_the_envelope_is_the_direct_run_ups(
    scenario: Scenario, small: Certification
) -> None:
    table = small.envelope[_clause(small, "settling")]
    for case in table.cases:
        a = float(case.case.split()[2])
        rest = replace(scenario.base, latitude=case.latitude)
        run = replace(
            scenario,
            base=rest,
            initial=InitialState(alpha=math.radians(a)),
            simulation=replace(scenario.simulation, duration=6 * 3600.0),
        )
        # Settled as the clause reads it: the three readings and the whole record
        # between them inside the band (docs/certification.md).
        sr = simulated_settling(run)
        direct = settling_time(sr.trajectory.t, sr.heading_error, whole_record=True).time / 3600.0
        if math.isinf(direct):
            assert math.isinf(case.measured) and case.verdict == "fail", case
        else:
            # Readings are a minute apart and the envelope's run-up restarts each hour:
            # a reading at the band's edge may fall the other way, one minute.
            assert case.measured == pytest.approx(direct, abs=1.5 / 60.0), case
    # The figures: from 5 deg, 4.18 h at 45 deg and 4.43 h at 70; from -20 deg
    # never at 45 deg within 6 h, 5.78 h at 70 deg.
    by = {(round(math.degrees(c.latitude)), c.case): c.measured for c in table.cases}
    assert by[(70, "switch-on azimuth +5 deg")] == pytest.approx(4.43, abs=0.02)
    assert by[(70, "switch-on azimuth -20 deg")] == pytest.approx(5.78, abs=0.02)
    assert math.isinf(by[(45, "switch-on azimuth -20 deg")])
    worst = small.clauses[_clause(small, "settling")]
    assert worst.verdict == "fail" and "never" not in f"{worst.margin}"


def test_a_clause_passing_at_the_design_latitude_fails_the_envelope(
    scenario: Scenario, small: Certification
) -> None:
    # Tuned at 45 deg, the stop from 70 kn deflects the compass by its speed error's
    # change there (0.05 deg, a pass) but not at 70 deg (6.61 deg against 2 deg).
    opts = Options()
    at_45 = speed_change_clause(scenario, A821, math.radians(45.0), opts)
    assert at_45.verdict == "pass" and at_45.measured < 0.1
    i = _clause(small, "speed_change")
    result, table = small.clauses[i], small.envelope[i]
    assert result.verdict == "fail" and not small.passed
    assert math.degrees(table.worst_case.latitude) == pytest.approx(70.0)
    # The single-point run at 70 deg is the envelope's case there (the same run).
    at_70 = speed_change_clause(scenario, A821, math.radians(70.0), opts)
    assert result.measured == pytest.approx(at_70.measured, abs=1e-9)
    assert at_70.measured == pytest.approx(6.61, abs=0.01)
    # The figures at 0 and 60 deg (integrated runs: 0.01 deg, as printed there).
    for lat, figure in ((0.0, 1.83), (60.0, 2.57)):
        at = speed_change_clause(scenario, A821, math.radians(lat), opts)
        assert at.measured == pytest.approx(figure, abs=0.01)
    assert {c.case for c in table.cases} == {"stop on course 000", "speed-up on course 000"}


def test_the_envelopes_table_is_in_the_json(small: Certification) -> None:
    out = small.to_dict()
    assert out["scope"] == "envelope" and out["certification"] is True
    env = out["envelope"]
    assert env["conditions"]["latitudes_deg"] == pytest.approx(list(LATITUDES))
    keys = [e["key"] for e in env["clauses"]]
    assert keys == [c["key"] for c in out["clauses"]]
    settling = env["clauses"][keys.index("settling")]
    assert len(settling["cases"]) == len(LATITUDES) * len(AZIMUTHS)
    assert settling["worst"]["measured"] is None and settling["worst"]["verdict"] == "fail"
    # A run at one point of the envelope (what `certify` returns) says it is no
    # certification.
    # The linear stability at every latitude of the envelope.
    assert [round(math.degrees(c.latitude)) for c in small.stability] == [45, 70]
    assert all(c.stable for c in small.stability)
    quick = Certification(small.scenario, A821, small.clauses, 0.0).to_dict()
    assert quick["scope"] == "quick" and quick["certification"] is False
    assert "not a certification" in quick["scope_note"] and quick["envelope"] is None


def test_turn_conditions_state_the_lateral_acceleration(scenario: Scenario) -> None:
    opts = Options()
    turn = course_change_clause(scenario, A821, math.radians(45.0), opts)
    # 70 kn x 20 deg/s = 36.01 m/s x 0.3491 rad/s.
    assert "lateral acceleration v dK/dt = 12.6 m/s^2" in turn.conditions
    assert "rate of the speed change" not in turn.conditions
    iso = course_change_clause(scenario, standard("iso22090"), math.radians(45.0), opts)
    assert "lateral acceleration v dK/dt = 3.59 m/s^2" in iso.conditions  # 20 kn
    # East to west via south (a turn to starboard from 090): the 1.54 deg.
    east = course_change_clause(scenario, A821, math.radians(45.0), opts, course=math.radians(90.0))
    assert "from 090 via 180 to 270" in east.conditions
    assert east.measured == pytest.approx(1.54, abs=0.01)


def test_the_whole_envelope_of_each_standard() -> None:
    a821 = Envelope.whole(A821)
    assert [round(math.degrees(x)) for x in a821.latitudes] == [0, 10, 20, 30, 40, 50, 60, 70]
    assert len(a821.switch_on_azimuths) == 12
    assert max(abs(math.degrees(a)) for a in a821.switch_on_azimuths) == pytest.approx(175.0)
    assert [round(math.degrees(x)) for x in Envelope.whole(standard("a424")).latitudes][-1] == 60
    with pytest.raises(InputError, match="top latitude 60 deg; got 70 deg"):
        certify_envelope(load_scenario(EXAMPLE), "a424", envelope=a821)
    with pytest.raises(InputError, match="latitudes must not be empty"):
        Envelope(latitudes=())


def test_an_interrupted_envelope_keeps_the_clauses_done(scenario: Scenario) -> None:
    # Ctrl-C between two clauses (as the rolling clause's progress bar is made): the
    # static clauses, done, are kept with their table; the suite says where it stopped.
    def progress(key: str) -> None:
        if key == "rolling":
            raise KeyboardInterrupt

    envelope = Envelope(
        latitudes=(math.radians(30.0),),
        switch_on_azimuths=(math.radians(5.0),),
        turn_courses=(0.0,),
        speed_courses=(0.0,),
    )
    cert = certify_envelope(scenario, "a821", envelope=envelope, progress=progress)
    done = ("settling", "settle_point", "settle_rms", "repeatability")
    assert tuple(c.key for c in cert.clauses) == done
    assert tuple(t.key for t in cert.envelope) == done
    assert cert.stopped == (
        "interrupted between two simulations; clauses completed before it: "
        "settling, settle_point, settle_rms, repeatability"
    )
    assert not cert.passed
    # 30 deg as given, not 29.999999999999996.
    assert cert.to_dict()["envelope"]["clauses"][0]["cases"][0]["latitude_deg"] == 30.0

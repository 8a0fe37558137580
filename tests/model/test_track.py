"""A voyage that follows its latitude never reports one beyond the pole: the track's
furthest latitude is known in closed form, and a run that would reach 89 deg is refused
before it starts, naming the keys."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gyrocompass import InputError, simulate
from gyrocompass.cli.main import main
from gyrocompass.io import load_scenario
from gyrocompass.model import BaseMotion, Leg, Scenario

PAPER = Path(__file__).resolve().parents[2] / "examples" / "paper.toml"
R = 6.3e6  # the paper's Earth radius, m


def _northward(speed_kmh: float, minutes: float) -> Scenario:
    sc = load_scenario(PAPER)
    base = replace(sc.base, course=0.0, speed=speed_kmh / 3.6, follow_latitude=True)
    # Faster than the Earth's surface turns at 60 deg: warned of, and still a voyage.
    with pytest.warns(UserWarning, match="surface rotation speed"):
        return replace(sc, base=base, simulation=replace(sc.simulation, duration=60.0 * minutes))


def test_a_run_past_the_pole_is_refused_before_it_starts() -> None:
    # 10 000 km/h north for 30 min from 60 deg: 5000 km / 6300 km = 45.47 deg more,
    # 105.47 deg, a latitude that does not exist; both models refuse it.
    sc = _northward(10_000.0, 30.0)
    for model in ("exact", "averaged"):
        with pytest.raises(InputError) as info:
            simulate(sc, model=model)
        message = str(info.value)
        assert message.startswith(
            "base.follow_latitude: the voyage would reach latitude 105.5 deg at t = 1800 s"
        )
        assert "simulation.duration" in message and "\n" not in message


def test_the_furthest_latitude_is_the_quadrature_of_v_cos_k_over_r() -> None:
    # North-east from 40 deg, a turn to starboard through east at 1 deg/s (120 s), a
    # speed change (200 s), a steady leg: the ship heads north until the course passes
    # east at t = 10 s, south afterwards, so the extreme is mid-turn.
    base = BaseMotion(
        latitude=math.radians(40.0),
        speed=30.0,
        course=math.radians(80.0),
        legs=(Leg.turn(math.radians(200.0), math.radians(1.0)), Leg.speed_change(50.0, 0.1)),
        follow_latitude=True,
    )
    t_end = 600.0
    extreme = base.latitude_extreme(t_end, R)
    # Reference: phi' = v cos K / R by the trapezoidal rule on 6e5 steps (its error,
    # about dt^2 t_end max|phi'''| / 12, is below 1e-15 rad here).
    t = np.linspace(0.0, t_end, 600_001)
    v = np.full_like(t, base.speed)
    k = np.full_like(t, base.course)
    v0, k0 = base.speed, base.course
    for seg in base.segments(t_end):
        inside = (t >= seg.start) & (t <= seg.end)
        v[inside] = v0 + seg.speed_rate * (t[inside] - seg.start)
        k[inside] = k0 + seg.course_rate * (t[inside] - seg.start)
        v0 += seg.speed_rate * (seg.end - seg.start)
        k0 += seg.course_rate * (seg.end - seg.start)
    rate = v * np.cos(k) / R
    steps = 0.5 * (rate[1:] + rate[:-1]) * np.diff(t)
    phi = base.latitude + np.concatenate(([0.0], np.cumsum(steps)))
    far = int(np.argmax(np.abs(phi)))
    assert extreme.latitude == pytest.approx(phi[far], abs=1e-12)
    assert extreme.time == pytest.approx(10.0, abs=1e-9)  # the course crosses east
    assert t[far] == pytest.approx(10.0, abs=1e-3)  # the quadrature's grid agrees
    assert extreme.latitude > base.latitude
    # Without follow_latitude the latitude is the start one.
    fixed = replace(base, follow_latitude=False).latitude_extreme(t_end, R)
    assert (fixed.latitude, fixed.time) == (base.latitude, 0.0)


def test_a_voyage_that_stays_off_the_pole_runs_and_keeps_its_latitude() -> None:
    # 10 000 km/h north for 10 min from 60 deg: 15.16 deg more, 75.16 deg.
    sc = _northward(10_000.0, 10.0)
    with pytest.warns(UserWarning, match="surface rotation speed"):
        run = simulate(sc, model="averaged", output_step=60.0)
    assert run.completed
    expected = 60.0 + math.degrees(10_000 / 3.6 * 600.0 / R)
    # The averaged model integrates phi' = v cos K / R with the Taylor tolerance 1e-14.
    assert math.degrees(float(run.latitude[-1])) == pytest.approx(expected, rel=1e-9)


def test_the_command_refuses_it_before_making_its_output_directory(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = PAPER.read_text(encoding="utf-8")
    text = text.replace('course = "30 deg"', 'course = "0 deg"\nfollow_latitude = true')
    text = text.replace('speed = "100 km/h"', 'speed = "10000 km/h"')
    text = text.replace('duration = "1 s"', 'duration = "30 min"\noutput_step = "60 s"')
    path = tmp_path / "north.toml"
    path.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    for model in ("exact", "averaged"):
        assert main(["simulate", str(path), "--model", model, "--out", str(out)]) == 2
        err = [line for line in capsys.readouterr().err.splitlines() if "warning" not in line]
        assert err == [
            "gyrocompass simulate: error: base.follow_latitude: the voyage would reach latitude "
            "105.5 deg at t = 1800 s (base.speed 2777.78 m/s); the track must stay within "
            "|latitude| < 89 deg (it passes the pole there, and the equations divide by "
            "cos(latitude)): shorten simulation.duration, slow the ship or steer away from the "
            "pole"
        ]
        assert not out.exists()

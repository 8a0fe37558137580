"""``gyrocompass certify``: the envelope by default, each clause's worst case named;
``--quick`` labelled as not a certification; a run that never settles said so."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from gyrocompass.analysis.marine.envelope import Envelope
from gyrocompass.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
SMALL = str(ROOT / "examples" / "certify-small.toml")
EXAMPLE = str(ROOT / "examples" / "certify.toml")


def test_quick_is_labelled_not_a_certification(capsys: pytest.CaptureFixture[str]) -> None:
    # At one point of each clause the small design passes A.821 (exit 0): the label says
    # that this is not a certification.
    assert main(["certify", SMALL, "--quick"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[1] == (
        "  QUICK RUN      NOT A CERTIFICATION: each clause at one point of its envelope"
    )
    assert main(["certify", SMALL, "--quick", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["scope"] == "quick" and out["certification"] is False
    assert out["envelope"] is None


def test_a_run_that_never_settles_has_no_margin(capsys: pytest.CaptureFixture[str]) -> None:
    # From 45 deg of azimuth the example design does not settle within 6 h: it printed
    # "measured never h, ... margin never h".
    assert main(["certify", SMALL, "--quick", "--run-up-error", "45 deg"]) == 1
    out = capsys.readouterr().out
    assert "settling time (static): measured never settled, limit 6 h, margin none" in out
    assert "never h" not in out


def test_latitude_needs_quick(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["certify", SMALL, "--latitude", "60 deg"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert err[0].startswith("gyrocompass certify: error: --latitude applies to a --quick run")


def test_the_envelope_names_each_worst_case(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # The envelope cut to 70 deg, one switch-on azimuth, turns from north to both sides,
    # a stop and a speed-up on course north (the rolling clause's scan is most of its 5 s
    # of CPU).
    small = Envelope(
        latitudes=(math.radians(70.0),),
        switch_on_azimuths=(math.radians(5.0),),
        turn_courses=(0.0,),
        speed_courses=(0.0,),
    )
    monkeypatch.setattr(Envelope, "whole", classmethod(lambda cls, std: small))
    assert main(["certify", EXAMPLE]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert lines[1] == (
        "  ENVELOPE       each clause's worst case over latitudes 70 deg, switch-on azimuths "
        "+5 deg, 180 deg turns to starboard and port from courses 0, stops and speed-ups on "
        "courses 0"
    )
    i = next(k for k, line in enumerate(lines) if "error after a rapid speed change" in line)
    # The stop from 70 kn at 70 deg: 6.61 deg (limit 2 deg), the speed-up 6.50 deg.
    assert "FAIL" in lines[i] and "measured 6.61 deg" in lines[i]
    assert lines[i + 1].strip() == (
        "worst of 2 cases: latitude 70 deg, stop on course 000; 2 of 2 fail"
    )
    i = next(k for k, line in enumerate(lines) if "error after a 180 deg course change" in line)
    assert "measured 14.7 deg" in lines[i]
    assert lines[i + 1].strip() == (
        "worst of 2 cases: latitude 70 deg, turn to port from 000; 2 of 2 fail"
    )

"""Ballistic compensation set with the latitude: the instrument Schuler-tuned at each
latitude, its damping scaled with it; the stop from 70 kn at 70 deg within A.821's 2 deg
with it, 6.61 deg without."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from gyrocompass.analysis.marine.certification import Options, speed_change_clause, standard
from gyrocompass.analysis.marine.clauses import _at_rest
from gyrocompass.analysis.marine.compensation import check_compensation, latitude_compensated
from gyrocompass.analysis.marine.schuler import schuler_period, undamped_period
from gyrocompass.analysis.marine.settling import settle_point
from gyrocompass.cli.main import main
from gyrocompass.io import load_scenario
from gyrocompass.model import InputError

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


def test_the_gain_tunes_the_period_and_scales_the_damping() -> None:
    scenario = load_scenario(EXAMPLES / "certify.toml")
    inst = scenario.instrument
    for lat in (0.0, 70.0):
        phi = math.radians(lat)
        tuned = latitude_compensated(scenario, phi).instrument
        # Brent's method on the exact period to 1e-13: Schuler's within 1e-9.
        period = undamped_period(tuned, scenario.earth, phi)
        assert period == pytest.approx(schuler_period(scenario.earth), rel=1e-9)
        gain = tuned.pendulosity / inst.pendulosity
        assert tuned.damping.tilt == pytest.approx(inst.damping.tilt * gain, rel=1e-12)
        assert tuned.rotor == inst.rotor
    # Tuned at 45 deg (2.864 mm): 2.022 mm at the equator, 5.929 mm at 70 deg
    # (`gyrocompass design --schuler-latitude`).
    assert latitude_compensated(scenario, 0.0).instrument.offset == pytest.approx(
        2.0217e-3, abs=1e-7
    )


def test_damping_in_azimuth_keeps_its_ratio_at_every_latitude() -> None:
    # zeta = c_a Omega cos(lat)/(2 H omega_S): c_a scaled with m l ~ sec(lat) keeps it.
    scenario = load_scenario(EXAMPLES / "certify.toml")
    damping = replace(scenario.instrument.damping, tilt=0.0, azimuth=10.4)
    scenario = replace(scenario, instrument=replace(scenario.instrument, damping=damping))
    ratios = [
        settle_point(_at_rest(latitude_compensated(scenario, math.radians(x)), math.radians(x)))
        for x in (0.0, 45.0, 70.0)
    ]
    # The classical ratio; the exact slow pair differs from it by the Earth rate's own
    # stiffness (3.5e-3 cos^2 lat relative) and the nutation damper: 0.005.
    assert [r.damping_ratio for r in ratios] == pytest.approx([0.5, 0.5, 0.5], abs=0.005)


def test_the_stop_at_seventy_degrees_passes_with_the_compensation() -> None:
    scenario = load_scenario(EXAMPLES / "certify.toml")
    std, phi = standard("a821"), math.radians(70.0)
    bare = speed_change_clause(scenario, std, phi, Options())
    tuned = speed_change_clause(latitude_compensated(scenario, phi), std, phi, Options())
    # Integrated runs: 0.01 deg.  6.61 deg tuned at 45 deg; 0.21 deg tuned at 70 deg.
    assert bare.measured == pytest.approx(6.61, abs=0.01) and bare.verdict == "fail"
    assert tuned.measured == pytest.approx(0.21, abs=0.01) and tuned.verdict == "pass"


def test_bad_compensation_is_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(InputError, match="--compensation must be one of none, latitude"):
        check_compensation("speed")
    free = load_scenario(EXAMPLES / "certify.toml")
    free = replace(free, instrument=replace(free.instrument, offset=0.0))
    with pytest.raises(InputError, match=r"pendulum\.offset > 0"):
        latitude_compensated(free, 0.5)
    path = str(EXAMPLES / "certify-small.toml")
    for argv, message in (
        (["--compensation", "speed"], "--compensation must be one of none, latitude"),
        (["--compensation", "latitude", "--quick"], "--compensation applies to the envelope"),
    ):
        assert main(["certify", path, *argv]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and message in err[0], err
